"""The documentation: links and anchors resolve, quoted commands parse, the API reference is fresh
and deterministic, and the figure data reproduce the review's figures (symgeom.doctools)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from symgeom.doctools import DocsError, api, figures, links

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def pages():
    return api.build()


@pytest.fixture(scope="module")
def md_files():
    return links.markdown_files(ROOT)


# --------------------------------------------------------------------------- the real docs
def test_markdown_files_cover_the_docs(md_files):
    names = {p.relative_to(ROOT).as_posix() for p in md_files}
    assert {"README.md", "derivations/README.md", "docs/index.md", "docs/install.md",
            "docs/conventions.md", "docs/api/index.md", "derivations/01_timescales.py",
            "derivations/11_generating_a_solver.py"} <= names


def test_every_relative_link_resolves(md_files):
    assert links.check_links(md_files) == []


def test_every_quoted_command_parses():
    md_files = links.markdown_files(ROOT, include_api=False)
    found = [c for p in md_files for c in links.quoted_commands(p.read_text(encoding="utf-8"), str(p))]
    assert len(found) >= 20
    assert {c.argv[0] for c in found} >= {"verify", "audit", "generate", "reproduce", "bench", "docs"}
    assert links.check_commands(md_files) == []


def test_every_quoted_path_exists():
    md_files = links.markdown_files(ROOT, include_api=False)
    assert sum(len(links.quoted_paths(links.notebook_markdown(p) if p.suffix == ".py" else p.read_text()))
               for p in md_files) >= 20
    assert links.check_paths(md_files, ROOT) == []


def test_notebook_headers_are_checked():
    """The notebooks' Markdown cells count: their `symgeom verify --identity ...` must name real identities."""
    nb = ROOT / "derivations" / "03_rod_forces_and_moments.py"
    cmds = [c.argv for c in links.quoted_commands(links.notebook_markdown(nb))]
    assert ("verify", "--identity", "rod-virtual-work", "--identity", "rod-compatibility") in cmds
    assert all(links.check_command(c) is None for c in cmds)


def test_api_reference_is_fresh(pages):
    stale = api.check(ROOT / "docs" / "api", pages)
    assert stale == [], "run `symgeom docs api`: " + ", ".join(stale)


def test_docs_check_command():
    from symgeom.cli import main
    assert main(["docs", "check", "--root", str(ROOT)]) == 0


def test_figures_referenced_exist():
    for name in figures.figure_names():
        assert (ROOT / "docs" / "figures" / f"{name}.png").exists(), name


GUIDES = ("geometry.md", "membranes.md", "filaments.md", "codegen.md", "stability.md", "expressions.md",
          "problems.md")


def _guide_examples(path: Path) -> str:
    """The doctest text of the ```python blocks of a Markdown guide (fences removed)."""
    blocks, cur = [], None
    for line in path.read_text(encoding="utf-8").splitlines():
        if cur is None and line.strip().startswith("```python"):
            cur = []
        elif cur is not None and line.strip().startswith("```"):
            blocks.append("\n".join(cur))
            cur = None
        elif cur is not None:
            cur.append(line)
    return "\n\n".join(b for b in blocks if ">>>" in b)


@pytest.mark.parametrize("guide", GUIDES)
def test_guide_worked_example_output_is_real(guide):
    """The worked example of each user guide runs and prints exactly the output shown."""
    import doctest
    import io
    text = _guide_examples(ROOT / "docs" / guide)
    assert text.count(">>>") >= 5, guide
    test = doctest.DocTestParser().get_doctest(text, {}, guide, guide, 0)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    out = io.StringIO()
    runner.run(test, out=out.write)
    res = runner.summarize(verbose=False)
    assert res.failed == 0, out.getvalue()


# --------------------------------------------------------------------------- link and command checks
def test_link_checker_finds_broken_links_and_anchors(tmp_path):
    (tmp_path / "a.md").write_text("# Title\n\n## Same\n\n## Same\n\n<a id=\"custom\"></a>\n", encoding="utf-8")
    b = tmp_path / "b.md"
    b.write_text("[ok](a.md#title) [dup](a.md#same-1) [html](a.md#custom) [self](#here)\n\n# Here\n"
                 "[gone](missing.md) [bad](a.md#nope) [web](https://example.org/x.md)\n"
                 "`[not a link](nowhere.md)`\n\n```\n[in code](nowhere.md)\n```\n", encoding="utf-8")
    problems = links.check_links([b])
    assert len(problems) == 2
    assert "missing.md" in problems[0] and "does not exist" in problems[0]
    assert "#nope" in problems[1]


def test_slug_rules():
    assert links.slugify("Issue 9 — docs: API (generated)") == "issue-9--docs-api-generated"
    assert links.anchors("# A\n# A\n# A\n```\n# not a heading\n```\n") == {"a", "a-1", "a-2"}


def test_commands_are_extracted_from_code_only():
    text = ("symgeom verify is prose. `symgeom verify --json`\n"
            "```python\nimport symgeom\nsymgeom.verify\n```\n"
            "```\n.venv/bin/symgeom generate --check   # comment\npython -m symgeom audit && ls\n```\n")
    assert [c.argv for c in links.quoted_commands(text)] == [("verify", "--json"), ("generate", "--check"),
                                                            ("audit",)]


def test_command_checker_rejects_bad_commands():
    assert links.check_command(("verify", "--json")) is None
    assert links.check_command(("docs", "api", "--check")) is None
    assert links.check_command(("nosuchcommand",)) is not None
    assert "unrecognized" in links.check_command(("reproduce", "--frobnicate"))
    assert links.check_command(("docs", "figures", "--only", "nosuchfigure")) is not None
    assert links.check_command(("scene", "plan")) is None                  # naming the subcommand
    assert "required" in links.check_command(("scene", "sweep", "tether", "--processes", "2"))


def test_command_checker_rejects_unknown_names():
    """The parser takes any string for these; the checker knows what exists."""
    assert "unknown identity 'no-such-identity'" in links.check_command(("verify", "--identity", "no-such-identity"))
    assert "unknown chart" in links.check_command(("verify", "--chart", "klein-bottle"))
    assert links.check_command(("verify", "--identity", "codazzi", "--chart", "torus")) is None
    assert "unknown benchmark" in links.check_command(("bench", "nosuch"))
    assert "unknown catalogue module" in links.check_command(("generate", "--only", "nosuch"))
    assert links.check_command(("generate", "--only", "tube")) is None
    assert "unknown chart" in links.check_command(("derive", "membrane", "--chart", "nosuch"))
    assert "unknown built-in scene" in links.check_command(("scene", "run", "nosuch"))
    assert links.check_command(("scene", "run", "my_scene.toml")) is None            # a file, not a name
    assert "no reproduce row" in links.check_command(("reproduce", "--only", "nosuch"))
    assert links.check_command(("reproduce", "--only", "tube")) is None
    assert links.check_command(("scene", "plan", "FILE|NAME", "--set", "KEY=VALUE")) is None   # placeholders


def test_path_checker_and_notebook_markdown(tmp_path):
    (tmp_path / "derivations").mkdir()
    nb = tmp_path / "derivations" / "01_x.py"
    nb.write_text("# %% [markdown]\n# # Title\n# Run `python derivations/01_x.py`, see [b](../b.md),\n"
                  "# `derivations/02_gone.py` and `symgeom verify --identity nope`.\n\n# %%\n"
                  "x = 1  # `derivations/03_code_comment.py` is code, not Markdown\n", encoding="utf-8")
    text = links.notebook_markdown(nb)
    assert text.splitlines()[1] == "# Title" and "03_code_comment" not in text
    problems = links.check_paths([nb], tmp_path)
    assert len(problems) == 1 and "derivations/02_gone.py" in problems[0] and ":4:" in problems[0]
    assert [ln.target for ln in links.relative_links(nb)] == ["../b.md"]
    assert "does not exist" in links.check_links([nb])[0]
    assert "unknown identity" in links.check_commands([nb])[0]


def test_synopsis_expansion():
    v = links.expand_synopsis(("reproduce", "[--json]", "[--figures", "DIR]"))
    assert v == [("reproduce",), ("reproduce", "--figures", "DIR"), ("reproduce", "--json"),
                 ("reproduce", "--json", "--figures", "DIR")]
    assert links.expand_synopsis(("derive", "membrane|rod", "...")) == [("derive", "membrane"), ("derive", "rod")]


# --------------------------------------------------------------------------- the API generator
def test_render_docstring_sections():
    doc = """Summary line.

    Parameters
    ----------
    x : float
        First.
        Continued.
    flag : bool, optional

    Returns
    -------
    float

    Examples
    --------
    >>> f(1.0)
    2.0

    .. math:: a = b

    Literal::

        code here
    """
    md = api.render_docstring(doc)
    assert "- **x** (*float*) — First. Continued." in md
    assert "- **flag** (*bool, optional*)" in md
    assert "- *float*" in md
    assert "```python\n>>> f(1.0)\n2.0\n```" in md
    assert "```math\na = b\n```" in md
    assert "```\ncode here\n```" in md
    assert api.render_docstring("See :func:`~symgeom.jets.total_diff` and ``x``.") == "See `total_diff` and `x`."


def test_pages_are_deterministic_and_clean(pages):
    assert "index.md" in pages and "symgeom.geometry.surface.md" in pages
    assert len(pages) >= 60
    for name, text in pages.items():
        assert " at 0x" not in text, name
        assert str(ROOT) not in text, name                   # no absolute paths of this checkout
        assert text.startswith(api.MARKER), name
    surface = pages["symgeom.geometry.surface.md"]
    assert "### `Surface`" in surface and "#### `Surface.mean_curvature`" in surface
    assert api.safe_repr(frozenset({"b", "a"})) == "frozenset({'a', 'b'})"
    assert api.safe_repr(test_slug_rules) == "test_slug_rules"


def test_pages_do_not_depend_on_the_hash_seed(tmp_path, pages):
    env = dict(os.environ, PYTHONHASHSEED="4242",
               PYTHONPATH=os.pathsep.join([str(ROOT), *filter(None, [os.environ.get("PYTHONPATH")])]))
    proc = subprocess.run([sys.executable, "-m", "symgeom", "docs", "api", "--out", str(tmp_path / "api")],
                          cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert api.check(tmp_path / "api", pages) == []


def test_write_and_check(tmp_path, pages):
    out = tmp_path / "api"
    assert api.check(out, pages)[0].startswith("missing")
    written = api.write(out, pages)
    assert len(written) == len(pages) and api.check(out, pages) == []
    assert api.write(out, pages) == []                       # nothing changes the second time
    (out / "symgeom.jets.md").write_text(api.MARKER + "\nold\n", encoding="utf-8")
    (out / "symgeom.gone.md").write_text(api.MARKER + "\n# a removed module\n", encoding="utf-8")
    (out / "notes.md").write_text("# hand-written, not generated\n", encoding="utf-8")
    problems = api.check(out, pages)
    assert any(p.startswith("stale") and "symgeom.jets.md" in p for p in problems)
    assert any(p.startswith("extra") and "symgeom.gone.md" in p for p in problems)
    api.write(out, pages)
    assert api.check(out, pages) == [] and (out / "notes.md").exists() and not (out / "symgeom.gone.md").exists()
    assert (os.stat(out / "index.md").st_mode & 0o777) == 0o644


def test_module_needing_an_absent_dependency_is_documented_from_source(tmp_path, monkeypatch):
    pkg = tmp_path / "symgeom_docs_fakepkg"
    pkg.mkdir()
    (pkg / "__init__.py").write_text('"""Fake package."""\n', encoding="utf-8")
    (pkg / "needs.py").write_text('"""Needs an absent dependency."""\nimport no_such_dependency_xyz\n'
                                  '__all__ = ["f"]\n\ndef f(a, b=1):\n    """Add.\n\n    Parameters\n'
                                  '    ----------\n    a : int\n        First.\n    """\n\n'
                                  'def g():\n    """Not exported."""\n', encoding="utf-8")
    monkeypatch.syspath_prepend(str(tmp_path))
    pages = api.build(api.ApiOptions(package="symgeom_docs_fakepkg"))
    page = pages["symgeom_docs_fakepkg.needs.md"]
    assert "needs `no_such_dependency_xyz`" in page
    assert "f(a, b=1)" in page and "- **a** (*int*) — First." in page and "`g`" not in page
    (pkg / "broken.py").write_text("import symgeom_docs_fakepkg.no_such_submodule\n", encoding="utf-8")
    with pytest.raises(DocsError, match="cannot import"):
        api.build(api.ApiOptions(package="symgeom_docs_fakepkg"))


def test_untracked_modules_are_reported(tmp_path, monkeypatch):
    """Pages of modules git does not track would be stale in a clean clone: they are listed."""
    import shutil
    pkg = tmp_path / "symgeom_docs_gitpkg"
    pkg.mkdir()
    (pkg / "__init__.py").write_text('"""Fake package."""\n', encoding="utf-8")
    (pkg / "fresh.py").write_text('"""A new module."""\n', encoding="utf-8")
    monkeypatch.syspath_prepend(str(tmp_path))
    options = api.ApiOptions(package="symgeom_docs_gitpkg")
    assert api.untracked_modules(options) == []                       # not a git checkout
    if shutil.which("git") is None:
        pytest.skip("git not installed")
    subprocess.run(["git", "init", "-q", str(tmp_path)], check=True, capture_output=True)
    assert api.untracked_modules(options) == ["symgeom_docs_gitpkg", "symgeom_docs_gitpkg.fresh"]
    (tmp_path / ".gitignore").write_text("fresh.py\n", encoding="utf-8")
    assert api.untracked_modules(options) == ["symgeom_docs_gitpkg"]   # as git: ignored files are not listed


def test_api_check_cli_exit_status(tmp_path, capsys):
    from symgeom.cli import main
    assert main(["docs", "api", "--check", "--out", str(tmp_path)]) == 1
    assert "missing" in capsys.readouterr().out


# --------------------------------------------------------------------------- figures: data
def test_circlehelix_data():
    from symgeom.problems.rft_filament.figures import circlehelix_data
    d = circlehelix_data(1.3)
    c = d["corrected"]["r"]
    assert np.abs(c[-1] - c[0]).max() < 1e-9                               # closed
    centre = c[:-1].mean(axis=0)
    assert np.allclose(np.linalg.norm(c - centre, axis=1), 1.3, atol=1e-6)  # a circle of radius R
    p = d["printed"]["r"]
    assert np.linalg.norm(p[-1] - p[0]) > 0.5                               # the printed one is open
    tip = d["helix"]["tip"] - d["helix"]["r"]
    assert np.allclose(np.linalg.norm(tip, axis=1), 1.3 / 4)               # |d_1| scaled by R/4


def test_twirling_data():
    from symgeom.problems.twirling.figures import twirling_data
    d = twirling_data(n=32, points=51)
    assert abs(d["onset"].omega_c - 8.8651357625) < 1e-8
    f = d["f"]
    assert abs(f[-1] - 1) < 1e-12 and abs(f[0]) < 1e-10                     # normalised; clamped base


def test_growth_data_sign_follows_the_elastic_factor():
    from symgeom.errors import SymgeomError
    from symgeom.problems.tube.figures import growth_data
    from symgeom.problems.tube.evaluation import elastic_factor
    for kind in ("pearling", "buckling"):
        d = growth_data(kind)
        assert d["ylim"][1] > 0
        for c in d["curves"]:
            e = elastic_factor(c["qa"], c["pbar"])
            away = np.abs(e) > 1e-6
            assert np.all(np.sign(c["rate"][away]) == -np.sign(e[away]))
    inf = [c for c in growth_data("pearling")["curves"] if c["dashed"]][0]
    assert inf["pbar"] == 3.0 and abs(inf["rate"][0] - 1.0) < 1e-3        # -(1 - pbar)/2 at q -> 0
    with pytest.raises(SymgeomError, match="pearling"):
        growth_data("wrinkling")


# --------------------------------------------------------------------------- figures: drawing
def test_figures_need_matplotlib(monkeypatch, tmp_path):
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    with pytest.raises(DocsError, match="matplotlib"):
        figures.write_figures(tmp_path, ["pearling"])


def test_figures_are_deterministic(tmp_path):
    pytest.importorskip("matplotlib")
    a = figures.write_figures(tmp_path / "a", ["pearling"])[0].read_bytes()
    b = figures.write_figures(tmp_path / "b", ["pearling"])[0].read_bytes()
    assert a[:8] == b"\x89PNG\r\n\x1a\n" and a == b
    assert b"matplotlib" not in a.lower()                                  # no Software metadata
    with pytest.raises(DocsError, match="unknown figure"):
        figures.write_figures(tmp_path, ["nosuch"])
