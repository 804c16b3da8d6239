"""The documentation site in a real browser: headless Chromium (Debian's ``chromium``, driven by
playwright without downloading a browser) loads the home page, a user guide, a notebook page and
an API page from the built site served on localhost.

Each page: no console error, no failed or off-machine request (every request outside 127.0.0.1 is
refused and counted), the equations typeset by MathJax (no raw ``$$``, ``\\(`` or ``\\[`` left in the
visible text), every image loaded; the site's search finds the Guven pages.  Screenshots go to the
test's temporary directory (their paths are printed).

The test builds the site strictly (``symgeom docs build``, which executes the notebooks), as CI does
by running the README's test command; ``SYMGEOM_SITE_DIR`` names a site built beforehand instead.  The test
skips, saying why, when playwright, the browser or the docs extra is missing.
"""

from __future__ import annotations

import functools
import http.server
import importlib.util
import os
import shutil
import threading
from pathlib import Path
from urllib.parse import urlparse

import pytest

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run"]
PAGES = {  # name: (path, what must be on it)
    "home": ("", {"maths": False, "images": False}),
    "guide": ("membranes/", {"maths": False, "images": False}),
    "notebook": ("derivations/07_guven_stress/", {"maths": True, "images": True}),
    "api": ("api/symgeom.problems.flat_membrane.solver/", {"maths": True, "images": False}),
}


def _chromium() -> str | None:
    for candidate in (os.environ.get("SYMGEOM_CHROMIUM"), "/usr/bin/chromium", shutil.which("chromium"),
                      shutil.which("chromium-browser")):
        if candidate and Path(candidate).exists():
            return candidate
    return None


@pytest.fixture(scope="module")
def site_dir(tmp_path_factory):
    given = os.environ.get("SYMGEOM_SITE_DIR")
    if given:
        path = Path(given)
        assert (path / "index.html").exists(), f"SYMGEOM_SITE_DIR={given} holds no built site"
        return path
    if importlib.util.find_spec("mkdocs") is None:
        pytest.skip("the docs extra is not installed (pip install -e '.[docs]'), so the site cannot be built")
    from symgeom.doctools.cli import build_site
    out = tmp_path_factory.mktemp("site")
    assert build_site(ROOT, out) == 0, "symgeom docs build failed (see its output above)"
    return out


@pytest.fixture(scope="module")
def server(site_dir):
    handler = functools.partial(_QuietHandler, directory=str(site_dir))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}/"
    httpd.shutdown()
    httpd.server_close()
    thread.join(timeout=10)


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format, *args):  # noqa: A002 - the base class's signature
        pass


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    if importlib.util.find_spec("playwright") is None:
        pytest.skip("playwright is not installed (pip install -e '.[docs]')")
    chromium = _chromium()
    if chromium is None:
        pytest.skip("no Chromium browser (/usr/bin/chromium): apt-get install chromium (CI installs it)")
    from playwright.sync_api import sync_playwright
    profile = tmp_path_factory.mktemp("chromium-profile")          # a fresh --user-data-dir
    with sync_playwright() as p:
        context = p.chromium.launch_persistent_context(str(profile), executable_path=chromium, headless=True,
                                                       args=CHROMIUM_ARGS, viewport={"width": 1280, "height": 900})
        yield context
        context.close()


class _Watch:
    """Console errors, page errors, failed requests, HTTP errors and off-machine requests of a page."""

    def __init__(self, page):
        self.problems: list[str] = []
        page.on("console", lambda m: m.type == "error" and self.problems.append(f"console error: {m.text}"))
        page.on("pageerror", lambda e: self.problems.append(f"page error: {e}"))
        page.on("requestfailed", lambda r: self.problems.append(f"request failed: {r.url} ({r.failure})"))
        page.on("response", lambda r: r.status >= 400 and self.problems.append(f"HTTP {r.status}: {r.url}"))
        page.route("**/*", self._route)

    def _route(self, route):
        host = urlparse(route.request.url).hostname
        if host not in ("127.0.0.1", "localhost", None):
            self.problems.append(f"off-machine request refused: {route.request.url}")
            route.abort()
        else:
            route.continue_()


def _load(browser, url: str):
    page = browser.new_page()
    watch = _Watch(page)
    page.goto(url, wait_until="networkidle")
    return page, watch


@pytest.mark.parametrize("name", list(PAGES))
def test_page_renders_in_chromium(name, browser, server, tmp_path):
    path, need = PAGES[name]
    page, watch = _load(browser, server + path)
    try:
        page.wait_for_function("document.body.dataset.mathjax === 'typeset'", timeout=60_000)
        text = page.inner_text("article")
        assert len(text) > 500, f"{name}: the page shows almost nothing"
        for raw in ("$$", "\\(", "\\[", "\\frac", "\\begin{"):
            assert raw not in text, f"{name}: raw TeX {raw!r} left in the visible text"
        typeset = page.locator("article mjx-container").count()
        if need["maths"]:
            assert typeset >= 2, f"{name}: only {typeset} typeset equations"
            assert page.locator("article mjx-container merror").count() == 0, f"{name}: a TeX error in an equation"
        images = page.evaluate("""Array.from(document.querySelectorAll('article img')).map(
            i => [i.getAttribute('src').slice(0, 40), i.complete && i.naturalWidth > 0])""")
        assert all(ok for _, ok in images), f"{name}: images not loaded: {[s for s, ok in images if not ok]}"
        if need["images"]:
            assert len(images) >= 1, f"{name}: no figure"
        shot = tmp_path / f"{name}.png"
        page.screenshot(path=str(shot))
        print(f"screenshot: {shot}")
        assert shot.stat().st_size > 10_000
        for what, selector in (("maths", "article mjx-container"), ("figure", "article img")):
            if need["maths" if what == "maths" else "images"]:
                page.locator(selector).first.scroll_into_view_if_needed()
                page.screenshot(path=str(tmp_path / f"{name}-{what}.png"))
                print(f"screenshot: {tmp_path / f'{name}-{what}.png'}")
        assert watch.problems == [], f"{name}: " + "; ".join(watch.problems)
    finally:
        page.close()


def test_search_finds_guven(browser, server, tmp_path):
    page, watch = _load(browser, server)
    try:
        page.locator("label.md-search__icon, .md-search__input").first.click()
        page.fill("input.md-search__input", "Guven")
        page.wait_for_selector(".md-search-result__item", timeout=60_000)
        hrefs = page.eval_on_selector_all(".md-search-result__item a", "els => els.map(e => e.href)")
        assert any("07_guven_stress" in h for h in hrefs), hrefs
        assert any("membranes" in h for h in hrefs), hrefs
        page.screenshot(path=str(tmp_path / "search.png"))
        print(f"screenshot: {tmp_path / 'search.png'}")
        assert watch.problems == [], "; ".join(watch.problems)
    finally:
        page.close()
