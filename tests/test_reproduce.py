"""``symgeom reproduce``: the row registry and the command."""

import json
import types

import pytest

from symgeom.reproduce import cli
from symgeom.reproduce.rows import Computed, Row, all_rows, evaluate

REQUIRED = {"twirling.omega_c", "twirling.chi", "ripple.rate", "tube.p0", "tube.pearling_threshold_pbar",
            "tube.pearling_critical_tension", "tube.buckling_threshold_pbar", "tube.buckling_qa",
            "tube.fastest_qa.p3_lsd1000", "tube.fastest_qa.p3_lsdinf", "tube.max_rate.p3_lsd1000",
            "tube.max_rate.p3_lsdinf", "tether.radius", "tether.force", "timescales.sopc.tau_s",
            "timescales.sopc.tau_b"}


def test_registry_has_required_ids():
    ids = [r.id for r in all_rows()]
    assert REQUIRED <= set(ids) and len(ids) == len(set(ids))


def test_status_logic():
    ok = Row("t.a", "q", 8.9, lambda c: 8.865, "x", decimals=1)
    bad = Row("t.b", "q", 22.9, lambda c: 22.8456, "x", decimals=1, differs_note="why")
    new = Row("t.c", "q", None, lambda c: Computed(0.2, "n"), "x")
    dec = Row("t.d", "q", 1e-7, lambda c: 5e-8, "x", log_decade=True)
    assert evaluate(ok, {})["status"] == "agrees"
    r = evaluate(bad, {})
    assert r["status"] == "differs" and r["note"].startswith("why") and abs(r["rel_diff"] - 0.0543 / 22.9) < 1e-4
    assert evaluate(new, {})["status"] == "new"
    assert evaluate(dec, {})["status"] == "agrees"


def test_missing_provider_is_an_error_not_a_number():
    def compute(ctx):
        import symgeom.nonexistent_provider  # noqa: F401
    r = evaluate(Row("t.e", "q", 1.0, compute, "symgeom.nonexistent_provider"), {})
    assert r["status"] == "error" and r["computed"] is None and "nonexistent_provider" in r["note"]


def test_reproduce_subset_json(capsys):
    args = types.SimpleNamespace(json=True, figures=None, only="tube.buckling")
    assert cli.main(args) == 0
    out = json.loads(capsys.readouterr().out)
    res = {r["id"]: r for r in out["results"]}
    assert set(res) == {"tube.buckling_threshold_pbar", "tube.buckling_qa"}
    assert res["tube.buckling_threshold_pbar"]["status"] == "agrees"
    assert res["tube.buckling_qa"]["status"] == "differs" and abs(res["tube.buckling_qa"]["computed"] - 1.5537739740300374) < 1e-12
    assert set(out["results"][0]) == {"id", "quantity", "review_value", "computed", "rel_diff", "status", "seconds", "note"}
    assert out["total_seconds"] > 0


@pytest.mark.slow
def test_reproduce_all_rows(capsys):
    args = types.SimpleNamespace(json=True, figures=None, only=None)
    assert cli.main(args) == 0
    res = {r["id"]: r for r in json.loads(capsys.readouterr().out)["results"]}
    assert REQUIRED <= set(res)
    assert all(r["status"] != "error" for r in res.values()), {k: r["note"] for k, r in res.items() if r["status"] == "error"}
    assert res["twirling.omega_c"]["status"] == "agrees"
    assert res["twirling.chi"]["status"] == "differs"
    assert abs(res["twirling.chi"]["computed"] - 22.8455877672) < 1e-8
    assert res["tube.max_rate.p3_lsdinf"]["computed"] == 1.0
    assert res["tether.force"]["computed"] == 1.0 and res["tether.force"]["status"] == "differs"


def test_figures_message_without_or_with_matplotlib(tmp_path):
    from symgeom.problems.tube.figures import curves
    from symgeom.reproduce.figures import write_figures
    c = curves("buckling")
    assert len(c) == 4 and all(len(x) == len(y) for _, x, y, _ in c)
    msg = write_figures(str(tmp_path))
    try:
        import matplotlib  # noqa: F401
        assert (tmp_path / "pearling.png").exists() and (tmp_path / "buckling.png").exists()
    except ImportError:
        assert "matplotlib" in msg


def test_figures_are_written_when_matplotlib_is_available(tmp_path):
    import pytest
    pytest.importorskip("matplotlib")
    from symgeom.reproduce.figures import write_figures
    write_figures(str(tmp_path))
    for name in ("pearling.png", "buckling.png"):
        p = tmp_path / name
        assert p.is_file() and p.stat().st_size > 10000
