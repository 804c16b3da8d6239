"""The wheel a user gets: build it, install it into a fresh venv and run symgeom from elsewhere.

Nothing here needs the network: the wheel is built with this environment's setuptools (the test
extra brings setuptools >= 77) without build isolation, and the fresh venv takes symgeom from the
wheel while finding its dependencies (sympy, numpy, scipy, ...) through a ``.pth`` line pointing
at this environment's site-packages.
"""

import json
import os
import shutil
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest
from installtools import IGNORE, run

ROOT = Path(__file__).resolve().parent.parent
GENERATED = sorted(p.name for p in (ROOT / "generated").glob("*.py"))


pytestmark = pytest.mark.slow


def build_wheel(tmp: Path) -> Path:
    import setuptools
    major = int(setuptools.__version__.split(".")[0])
    assert major >= 77, (f"setuptools {setuptools.__version__} cannot build this project without network "
                         "(PEP 639 license metadata): pip install -e '.[test]' brings setuptools >= 77")
    tmp.mkdir(parents=True)
    src = tmp / "src"
    shutil.copytree(ROOT, src, ignore=IGNORE)
    dist = tmp / "dist"
    run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "--no-index", "-q",
          "-w", dist, src], cwd=tmp)
    (whl,) = dist.glob("symgeom-*.whl")
    return whl


def make_venv(wheel: Path, tmp: Path) -> dict:
    """A fresh venv with the wheel installed; dependencies from this environment via a .pth file."""
    tmp.mkdir(parents=True)
    env_dir = tmp / "venv"
    run([sys.executable, "-m", "venv", env_dir], cwd=tmp)          # its pip comes from ensurepip (offline)
    py = env_dir / ("Scripts/python.exe" if os.name == "nt" else "bin/python")
    run([py, "-m", "pip", "install", "--no-deps", "--no-index", "-q", wheel], cwd=tmp)
    site = Path(run([py, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"], cwd=tmp).stdout.strip())
    ours = {sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]}
    (site / "_symgeom_test_deps.pth").write_text("".join(f"{p}\n" for p in sorted(ours)), encoding="utf-8")
    work = tmp / "elsewhere"          # the user's working directory: no checkout in sight
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "SYMGEOM_CACHE", "PYTHONHOME")}
    env.update(XDG_CACHE_HOME=str(tmp / "xdg"), HOME=str(tmp / "home"), MPLBACKEND="Agg")
    return {"py": py, "bin": py.parent, "site": site, "work": work, "env": env, "tmp": tmp}


def check_contents(wheel):
    with zipfile.ZipFile(wheel) as z:
        names = set(z.namelist())
        meta = next(z.read(n).decode() for n in names if n.endswith(".dist-info/METADATA"))
    assert {f"symgeom/generated/{n}" for n in GENERATED} <= names
    assert not any(n.startswith("generated/") for n in names)
    assert {f"symgeom/codegen/templates/{p.name}" for p in (ROOT / "symgeom/codegen/templates").glob("*.j2")} <= names
    assert {f"symgeom/scenes/builtin/{p.name}" for p in (ROOT / "symgeom/scenes/builtin").glob("*.toml")} <= names
    assert "symgeom/audit/entries.json" in names
    source = {p.relative_to(ROOT).as_posix() for p in (ROOT / "symgeom").rglob("*.py") if "__pycache__" not in p.parts}
    assert source <= names, sorted(source - names)
    assert any(n.endswith(".dist-info/licenses/LICENSE") for n in names)
    assert "License-Expression: MIT" in meta and "License-File: LICENSE" in meta
    assert "Requires-Dist: platformdirs" in meta


def check_installed_package(venv):
    code = ("import json, symgeom, symgeom.codegen as cg; m = cg.load('membrane_monge'); "
            "print(json.dumps([symgeom.__file__, m.__name__, m.__file__, str(cg.generated_dir()), "
            "cg.checkout_root() is None]))")
    sym, name, mod, gen, no_checkout = json.loads(run([venv["py"], "-c", code], cwd=venv["work"],
                                                       env=venv["env"]).stdout)
    site = venv["site"].resolve()
    assert Path(sym).resolve().is_relative_to(site), sym          # the wheel, not the checkout
    assert name == "symgeom.generated.membrane_monge" and Path(mod).resolve().is_relative_to(site)
    assert Path(gen) == site / "symgeom" / "generated" and no_checkout


def check_reproduce(venv):
    from symgeom.reproduce.rows import all_rows

    env = dict(venv["env"], SYMGEOM_CACHE=str(venv["tmp"] / "kernels"))
    res = run([venv["bin"] / "symgeom", "reproduce", "--json"], cwd=venv["work"], env=env, check=False)
    assert res.returncode == 0, res.stderr[-3000:]
    rows = json.loads(res.stdout)["results"]
    errors = {r["id"]: r["note"] for r in rows if r["status"] == "error"}
    assert errors == {}
    assert {r["id"] for r in rows} == {r.id for r in all_rows()}       # every row ran, none skipped
    assert not list(venv["work"].iterdir())                           # nothing written into the cwd


def check_generate(venv):
    site, env = venv["site"], venv["env"]
    symgeom = venv["bin"] / "symgeom"
    res = run([symgeom, "generate", "--check"], cwd=venv["work"], env=env)
    assert f"{len(GENERATED)} files fresh in {site.resolve() / 'symgeom' / 'generated'}" in res.stdout

    def tree():
        return {p: p.stat().st_mtime_ns for p in site.rglob("*") if "__pycache__" not in p.parts}

    before = tree()
    res = run([symgeom, "generate"], cwd=venv["work"], env=env)
    cache = venv["tmp"] / "xdg" / "symgeom" / "generated"                 # platformdirs, $XDG_CACHE_HOME
    assert sorted(p.name for p in cache.glob("*.py")) == GENERATED
    for n in GENERATED:
        assert (cache / n).read_text(encoding="utf-8") == (site / "symgeom" / "generated" / n).read_text(encoding="utf-8")
    assert str(cache) in res.stdout and "user cache" in res.stdout
    res = run([symgeom, "generate", "--only", "tube", "--out", site / "symgeom" / "generated"], cwd=venv["work"],
               env=env, check=False)
    assert res.returncode == 2 and "refusing to write" in res.stderr
    assert tree() == before                                             # site-packages untouched
    res = run([symgeom, "generate", "--only", "tube"], cwd=venv["work"], env=dict(env, SYMGEOM_CACHE=str(venv["tmp"] / "c2")))
    assert (venv["tmp"] / "c2" / "tube.py").is_file()


def test_wheel_builds_installs_and_runs_elsewhere(tmp_path):
    """One test (the build and the venv are shared by the checks, also under pytest-xdist)."""
    wheel = build_wheel(tmp_path / "build")
    check_contents(wheel)
    venv = make_venv(wheel, tmp_path / "install")
    check_installed_package(venv)
    check_reproduce(venv)
    check_generate(venv)
