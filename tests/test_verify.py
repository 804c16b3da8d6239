"""The identity catalogue: every identity proved on every chart, and the CLI contract."""

import json
import subprocess
import sys

import pytest

from symgeom.verify.registry import collect, run

FAST = ["plane", "sphere", "cylinder", "torus", "catenoid", "helicoid", "monge", "revolution"]


@pytest.mark.parametrize("chart", FAST)
def test_catalogue_fast_charts(chart):
    res = run(charts=[chart])
    assert res, chart
    bad = [r for r in res if r.status not in ("proved", "passed", "skipped")]
    assert not bad, bad


HEAVY = ["ellipsoid", "perturbed_tube", "generic"]
# one test per (identity, heavy chart), so that a parallel run (pytest -n) spreads the minute-long
# proofs over the workers instead of queueing them behind one test
HEAVY_CASES = [(i.name, ch) for i in collect() for ch in i.charts if ch in HEAVY]


def test_heavy_cases_cover_every_heavy_chart():
    assert {ch for _, ch in HEAVY_CASES} == set(HEAVY)


@pytest.mark.slow
@pytest.mark.parametrize("identity,chart", HEAVY_CASES, ids=[f"{i}-{c}" for i, c in HEAVY_CASES])
def test_catalogue_heavy_charts(identity, chart):
    res = run(identities=[identity], charts=[chart], include_slow=True)
    assert res, (identity, chart)
    bad = [r for r in res if r.status not in ("proved", "passed")]
    assert not bad, bad


def test_numeric_checks_are_not_called_proofs():
    res = run(identities=["gauss-bonnet"])
    assert {r.status for r in res} == {"passed"}


def test_cli_json():
    out = subprocess.run([sys.executable, "-m", "symgeom", "verify", "--json", "--chart", "plane",
                          "--identity", "codazzi"], capture_output=True, text=True, check=True)
    data = json.loads(out.stdout)
    assert set(data) == {"results", "total_seconds"}
    (r,) = data["results"]
    assert {"identity", "chart", "status", "method", "seconds"} <= set(r)
    assert r["status"] == "proved"


def test_cli_unknown_chart():
    out = subprocess.run([sys.executable, "-m", "symgeom", "verify", "--chart", "klein"],
                         capture_output=True, text=True)
    assert out.returncode == 2 and "unknown chart" in out.stderr
