"""Every report command (reproduce, verify, audit, bench) exits 1 when a part of it fails, names the
failed parts on stderr, and still reports the other parts."""

import dataclasses
import json
import sys
import types

import pytest


def _ns(**kw):
    return types.SimpleNamespace(**kw)


# ------------------------------------------------------------------ reproduce
def _boom(ctx):
    raise RuntimeError("provider exploded")


def test_reproduce_exits_1_when_a_row_errors(monkeypatch, capsys):
    from symgeom.reproduce import cli
    from symgeom.reproduce.rows import all_rows

    rows = [r for r in all_rows() if r.id.startswith("tube.buckling")]
    assert len(rows) == 2
    broken = (dataclasses.replace(rows[0], compute=_boom), rows[1])
    monkeypatch.setattr(cli, "select", lambda only: broken)
    assert cli.main(_ns(json=True, figures=None, only="tube.buckling")) == 1
    cap = capsys.readouterr()
    res = {r["id"]: r for r in json.loads(cap.out)["results"]}
    assert res[rows[0].id]["status"] == "error" and "provider exploded" in res[rows[0].id]["note"]
    assert res[rows[1].id]["status"] == "differs" and res[rows[1].id]["computed"] is not None
    assert f"1 of 2 rows failed (status error): {rows[0].id}" in cap.err

    assert cli.main(_ns(json=False, figures=None, only="tube.buckling")) == 1
    cap = capsys.readouterr()
    assert rows[1].id in cap.out and "error 1" in cap.out and rows[0].id in cap.err

    monkeypatch.setattr(cli, "select", lambda only: rows)     # the same rows, none failing
    assert cli.main(_ns(json=True, figures=None, only="tube.buckling")) == 0
    assert capsys.readouterr().err == ""


def test_reproduce_figures_that_cannot_be_written_are_a_failure(monkeypatch, capsys, tmp_path):
    from symgeom.reproduce import cli

    monkeypatch.setitem(sys.modules, "matplotlib", None)      # `import matplotlib` raises ImportError
    assert cli.main(_ns(json=True, figures=str(tmp_path / "fig"), only="tube.buckling")) == 1
    cap = capsys.readouterr()
    assert len(json.loads(cap.out)["results"]) == 2
    assert "needs matplotlib" in cap.err and "were not written" in cap.err


def test_reproduce_unknown_prefix_is_an_error(capsys):
    from symgeom.reproduce import cli
    assert cli.main(_ns(json=True, figures=None, only="no.such.row")) == 2
    assert "no problem is 'no.such.row' and no row id starts with it" in capsys.readouterr().err


# ------------------------------------------------------------------ verify
def test_verify_exits_1_when_an_identity_raises(monkeypatch, capsys):
    from symgeom.verify import cli, registry

    real = registry.collect()

    def broken(chart):
        if chart == "sphere":
            raise ZeroDivisionError("identity exploded")
        return next(i for i in real if i.name == "k-symmetric").check(chart)

    patched = [dataclasses.replace(i, check=broken) if i.name == "k-symmetric" else i for i in real]
    monkeypatch.setattr(registry, "collect", lambda modules=registry.MODULES: patched)
    args = _ns(json=True, chart=["plane", "sphere"], identity=["k-symmetric"], list=False, all=False)
    assert cli.main(args) == 1
    cap = capsys.readouterr()
    res = {r["chart"]: r for r in json.loads(cap.out)["results"]}
    assert res["plane"]["status"] == "proved"
    assert res["sphere"]["status"] == "error" and "identity exploded" in res["sphere"]["detail"]
    assert "1 of 2 checks not proved: k-symmetric on sphere (error)" in cap.err

    monkeypatch.setattr(registry, "collect", lambda modules=registry.MODULES: real)
    assert cli.main(args) == 0
    assert capsys.readouterr().err == ""


# ------------------------------------------------------------------ audit
def test_audit_internal_error_is_a_failure_an_erratum_is_not():
    from symgeom.audit.cli import internal_error
    from symgeom.audit.ledger import Row

    row = lambda status, detail: Row("x", None, "II A", "", "eq", 1, "q", "k", "c", status, "", "", None, detail)
    assert internal_error(row("discrepancy", "printed form fails: TypeError: bad operand | corrected form passes: ok"))
    assert internal_error(row("discrepancy", "printed form fails: KeyError: 'a' (no corrected form curated)"))
    assert internal_error(row("discrepancy", "printed form fails: x | corrected form ALSO FAILS: y"))
    # findings about the review: symgeom's own verdicts and plain failing residuals
    assert internal_error(row("discrepancy", "printed form fails: AuditError: sum of vectors and scalars")) is None
    assert internal_error(row("discrepancy", "printed form fails: DimensionError: exp of a length")) is None
    assert internal_error(row("discrepancy", "printed form fails: residual #0 is not zero (failed): x")) is None
    assert internal_error(row("verified", "TypeError: would not matter")) is None


def test_audit_exits_1_when_a_check_raises(monkeypatch, capsys, tmp_path):
    from symgeom.audit import checks, cli, ledger

    def boom(forms, params):
        raise RuntimeError("scaling check exploded")

    monkeypatch.setitem(checks.KINDS, "scaling", boom)
    real_entry = ledger.run_entry

    def run_entry(e, c, thorough=False):
        if e["id"] == "txt-019":
            raise KeyError("curation exploded")
        return real_entry(e, c, thorough)

    monkeypatch.setattr(ledger, "run_entry", run_entry)
    report = tmp_path / "audit.md"
    args = _ns(json=True, section="II B", write=str(report), thorough=False, status=None)
    assert cli.main(args) == 1
    cap = capsys.readouterr()
    d = json.loads(cap.out)
    status = {e["id"]: e["status"] for e in d["entries"]}
    scaling = {e["id"] for e in d["entries"] if e.get("check") == "scaling"}
    failed = scaling | {"txt-019"}
    assert len(scaling) >= 4 and {i for i, s in status.items() if s == "error"} == failed
    others = [s for i, s in status.items() if i not in failed]
    assert others.count("verified") >= 10 and "error" not in others
    assert d["summary"]["errors"] == len(failed)
    assert "scaling check exploded" in next(e for e in d["entries"] if e["id"] in scaling)["note"]
    assert "curation exploded" in next(e for e in d["entries"] if e["id"] == "txt-019")["note"]
    assert f"{len(failed)} of {len(status)} entries failed" in cap.err and "txt-019" in cap.err
    assert all(i in cap.err for i in scaling)
    assert "not written" in cap.err and not report.exists()

    args = _ns(json=False, section="II B", write=None, thorough=False, status=None)
    assert cli.main(args) == 1
    out = capsys.readouterr().out
    assert "errors (failures inside symgeom" in out and "eq-009" in out and "verified" in out


def test_audit_with_errata_only_exits_0_and_writes(tmp_path, capsys):
    from symgeom.audit import cli

    report = tmp_path / "audit.md"
    assert cli.main(_ns(json=True, section="II A", write=str(report), thorough=False, status=None)) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["summary"]["counts"]["discrepancy"] >= 1 and d["summary"]["errors"] == 0
    assert report.read_text().startswith("# Equation ledger")


# ------------------------------------------------------------------ bench
def test_bench_exits_1_when_a_benchmark_raises(monkeypatch, capsys, tmp_path):
    from symgeom.bench import cli

    def ok(quick=False):
        return {"title": "Codegen", "rows": [{"case": "a", "time_s": 1.0}], "text": "## Codegen\n\n| a | 1 |"}

    def boom(quick=False):
        raise RuntimeError("geometry worker failed:\nTraceback ...")

    monkeypatch.setitem(sys.modules, "symgeom.bench.geometry", types.SimpleNamespace(run=boom))
    monkeypatch.setitem(sys.modules, "symgeom.bench.codegen", types.SimpleNamespace(run=ok))
    report = tmp_path / "bench.md"
    args = _ns(names=["geometry", "codegen"], quick=True, json=True, write=str(report))
    assert cli.main(args) == 1
    cap = capsys.readouterr()
    d = json.loads(cap.out)
    assert d["codegen"]["rows"] == [{"case": "a", "time_s": 1.0}] and "geometry worker failed" in d["geometry"]["error"]
    assert "1 of 2 benchmarks failed: geometry (RuntimeError: geometry worker failed:)" in cap.err
    assert "not written" in cap.err and not report.exists()

    args = _ns(names=["geometry", "codegen"], quick=True, json=False, write=None)
    assert cli.main(args) == 1
    out = capsys.readouterr().out
    assert "FAILED: RuntimeError" in out and "## Codegen" in out

    args = _ns(names=["codegen"], quick=True, json=False, write=str(report))
    assert cli.main(args) == 0
    assert "| a | 1 |" in report.read_text()


def test_bench_unknown_name_is_exit_2(capsys):
    from symgeom.bench import cli
    assert cli.main(_ns(names=["nosuch"], quick=True, json=False, write=None)) == 2
    assert "unknown benchmark" in capsys.readouterr().err


@pytest.mark.parametrize("command", ["reproduce", "verify", "audit", "bench"])
def test_exit_status_is_documented(command):
    import importlib
    doc = importlib.import_module(f"symgeom.{command}.cli").__doc__
    assert "Exit status" in doc and "1 when" in doc
