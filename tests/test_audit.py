"""Tests of the equation ledger (symgeom.audit): extraction, curation, errata, mutation honesty, CLI."""

import json
from pathlib import Path

import pytest
import sympy as sp

from symgeom import registry
from symgeom.audit import check_catalog, checks, cli, extract, forms, ledger
from symgeom.audit.forms import AuditError

TEX = Path("/work/shared/seed/powers-rmp-2010.tex")
if not TEX.exists():  # the review ships next to the repository in other checkouts
    TEX = Path(__file__).resolve().parents[2] / "shared" / "seed" / "powers-rmp-2010.tex"


@pytest.fixture(scope="module")
def rows():
    return {r.id: r for r in ledger.run()}


def test_every_display_equation_has_an_entry():
    es = ledger.raw_entries()
    assert sum(e["source"] == "equation" for e in es) == 140
    assert sum(e["source"] == "eqnarray" for e in es) == 51
    assert len({e["id"] for e in es}) == len(es)


@pytest.mark.skipif(not TEX.exists(), reason="review source not available")
def test_quotes_are_exact_and_data_file_is_fresh():
    tex = TEX.read_text()
    fresh = extract.extract(tex)
    assert [e["quote"] for e in fresh] == [e["quote"] for e in ledger.raw_entries()]
    for e in fresh:
        assert e["quote"] in tex, e["id"]


def test_curations_match_entries():
    pairs = ledger.load()  # raises on unknown ids or drifted quotes
    cur = [c for _, c in pairs if c is not None]
    assert len(cur) == len(ledger.curations())
    for c in cur:
        assert c.check in (None,) + tuple(checks.KINDS), c.id
        assert c.status in (None, "definition", "quoted", "not-checkable"), c.id
        if c.status == "not-checkable":
            assert c.reason, c.id


def test_display_entries_all_curated(rows):
    missing = [r.id for r in rows.values() if r.source in ("equation", "eqnarray") and not r.curated]
    assert missing == []


def test_every_discrepancy_has_a_passing_correction(rows):
    disc = [r for r in rows.values() if r.status == "discrepancy"]
    assert len(disc) >= 20
    for r in disc:
        assert r.corrected, r.id
        assert "corrected form passes" in r.detail, (r.id, r.detail)


@pytest.mark.parametrize("eid", ["txt-004", "eq-004", "eq-022", "eq-027", "eq-049.1", "fig-05", "eq-116",
                                 "eq-140.1", "eq-140.3", "eq-142", "txt-265", "txt-271", "txt-286", "txt-293",
                                 "txt-301", "clm-07", "unit-05",
                                 # found on the printed form (issue 21): an index typo, a hat-t, claims in words
                                 "eq-080", "eq-077", "vcl-10", "vcl-11", "vcl-13", "vcl-19", "vcl-20", "vcl-21",
                                 "vcl-22", "vcl-24", "txt-242"])
def test_known_errata(rows, eid):
    assert rows[eid].status == "discrepancy", (eid, rows[eid].detail)


@pytest.mark.parametrize("eid", ["txt-002", "eq-009", "eq-010", "eq-016", "eq-089.2", "txt-152", "txt-292",
                                 "txt-284", "txt-258", "eq-147", "eq-021.1", "txt-059", "eq-140.2", "eq-117"])
def test_known_verified(rows, eid):
    assert rows[eid].status == "verified", (eid, rows[eid].detail)


def test_pending_checks_are_never_verified(rows):
    for r in rows.values():
        if "check not yet available" in (r.note or "") or "check not yet available" in (r.detail or ""):
            assert r.status == "not-checkable", r.id


def test_summary_coverage(rows):
    s = ledger.summary(list(rows.values()))
    c = s["counts"]
    assert s["checkable"] == c["verified"] + c["discrepancy"] + s["pending"]
    assert s["coverage"] == round((c["verified"] + c["discrepancy"]) / s["checkable"], 4)
    assert sum(c.values()) == s["entries"]


def test_the_index_typo_is_found_on_the_printed_form(rows):
    """eq-080 (eq. Christoffel) prints g^{gamma delta}(d_alpha g_{gamma beta} + ...): the index hygiene of
    the printed form finds the free delta; the transcription (which had silently written delta) passes."""
    r = rows["eq-080"]
    assert r.hygiene == "fails" and "^delta" in r.hygiene_note and r.printed == "hygiene"
    assert r.status == "discrepancy" and "corrected form passes" in r.detail


def test_summary_reports_the_printed_forms(rows):
    s = ledger.summary(list(rows.values()))["printed"]
    d = s["display"]
    assert d["entries"] == 191 and d["parsed"] >= 0.9 * 191
    assert set(d["not_parsed_ids"]) == {r.id for r in rows.values() if r.source in ("equation", "eqnarray")
                                        and r.parsed != "parsed"}
    assert all(d["not_parsed_ids"].values())  # each with its reason
    assert set(s["hygiene"]["fails"]) == {"eq-080", "txt-202"}
    assert s["claims"]["entries"] >= 20 and s["claims"]["discrepancy"] >= 8
    assert s["inline_auto"]["remaining_definitions"] < 178
    assert sum(v["entries"] for v in s["inline_auto"]["classes"].values()) == s["inline_auto"]["entries"]


def _mutation_cases():
    out = []
    for _e, c in ledger.load():
        if c is None or c.check in (None, "registry"):
            continue
        out.append(c.id)
    return out


def _entry(eid):
    return next(e for e, _ in ledger.load() if e["id"] == eid)


@pytest.mark.slow
@pytest.mark.parametrize("eid", _mutation_cases())
def test_mutants_fail(rows, eid):
    """For every verified entry, an altered equation must fail the same check: flip a sign, scale a
    term by 2, drop a term (exact checks), multiply a term by a length or square it (dimension and
    scaling checks: numerical factors are outside a scaling law), scale by 10 (numeric claims); shape
    claims of rods exclude sign flips (a mirror image of a circle or helix is one too)."""
    c = ledger.curations()[eid]
    e = _entry(eid)
    if rows[eid].status == "discrepancy":  # the printed form fails, the corrected one passes
        if rows[eid].printed == "hygiene":
            assert rows[eid].hygiene == "fails"
        else:
            assert not ledger.evaluate(c, ledger.checked_forms(e, c)).passed
        if c.corrected_forms:
            assert ledger.evaluate(c, ledger.forms_of(c, True), corrected=True).passed
        return
    if rows[eid].status != "verified":
        pytest.skip(f"{eid} is {rows[eid].status}")
    forms = ledger.checked_forms(e, c)  # the printed relations (or the transcription where none was lowered)
    kind = c.check
    muts = checks.mutants(forms, kind, families=c.param_dict.get("mutations"))
    assert muts, f"{eid}: no mutant could be built"
    fams = {}
    for desc, m in muts:  # grouped by form and family; within a group, stop at the first failing mutant
        key = (desc.split(":")[0], desc.split(":")[1].split(" term")[0])
        fams.setdefault(key, []).append((desc, m))
    failed = 0
    for group in fams.values():
        for desc, m in group:
            out = ledger.evaluate(c, m)
            if not out.passed:
                failed += 1
                break
            # an equivalent mutant? (the altered term evaluates to zero, e.g. an off-diagonal component of
            # a Kronecker delta): then dropping the term passes as well, and the mutant is the same equation
            i = int(desc.split()[1].rstrip(":"))
            k = int(desc.split("term ")[1].split()[0])
            lhs, rhs = forms[i]
            use_lhs = rhs == 0 or (getattr(rhs, "is_Atom", False) and not getattr(lhs, "is_Atom", True))
            side = lhs if use_lhs else rhs
            t = sp.Add.make_args(side)[k]
            dropped = list(forms)
            dropped[i] = (side - t, rhs) if use_lhs else (lhs, side - t)
            assert ledger.evaluate(c, tuple(dropped)).passed, f"{eid}: mutant '{desc}' still passes: {out.detail}"
    assert failed, f"{eid}: no mutant fails"


def test_registry_backed_entries_name_real_identities(rows):
    from symgeom.verify import registry
    names = {i.name for i in registry.collect()}
    for _e, c in ledger.load():
        if c is not None and c.check == "registry":
            r = rows[c.id]
            if r.status == "verified":
                assert c.param_dict["identity"] in names


def test_mutants_of_a_dimension_check():
    f = (forms.parse_form(("tau_s", "eta/Y*(L/a)**2")),)
    assert checks.run_check("scaling", f, {"balance": ("eta*u/tau_s", "a**2*Y*u/L**2")}).passed
    for desc, m in checks.mutants(f, "scaling"):
        assert not checks.run_check("scaling", m, {"balance": ("eta*u/tau_s", "a**2*Y*u/L**2")}).passed, desc


def test_cli_json_section(capsys):
    class A:
        json, section, write, thorough, status = True, "II A", None, False, None
    assert cli.main(A) == 0
    d = json.loads(capsys.readouterr().out)
    assert set(d) == {"entries", "summary", "total_seconds"}
    assert all(e["section"] == "II A" for e in d["entries"])
    for k in ("id", "label", "section", "quote", "kind", "check", "status", "dimensions", "note", "corrected"):
        assert k in d["entries"][0]


def test_markdown_report(rows):
    from symgeom.audit import report
    rs = list(rows.values())
    md = report.markdown(rs, ledger.summary(rs), 1.0)
    assert "## Errata" in md and "txt-293" in md and "## II A" in md


# ------------------------------------------------------------------ check names: generic or registered
def _exact_check_names():
    return {c.id: c.param_dict["fn"] for c in ledger.curations().values() if c.check == "exact"}


def test_every_check_name_used_by_an_entry_resolves():
    names = _exact_check_names()
    assert len(names) >= 100
    for eid, name in names.items():
        assert callable(check_catalog.find_check(name)), eid
    # and every check defined, generic or registered, is used by an entry (no dead checks)
    assert set(check_catalog.all_check_names()) == set(names.values())


def test_problem_checks_live_with_their_problems():
    """The audit holds no check of a particular problem: the tube's, the twirling filament's, the
    ripple's and the tether's come from the registered problems, and none of the audit's generic
    modules defines them."""
    owners = {"tube_linear": "tube", "tube_continuity": "tube", "tube_E": "tube", "tube_growth": "tube",
              "pearling_threshold": "tube", "buckling_threshold": "tube", "tube_dynamical_factor": "tube",
              "twist_profile": "twirling", "complex_linearised": "twirling", "ripple_stokes": "ripple",
              "ripple_stress_jump": "ripple", "cylinder_balance": "tether", "tubule_stress": "tether"}
    for name, problem in owners.items():
        assert check_catalog.check_owner(name) == problem, name
        assert registry.get(problem).check_map()[name] is check_catalog.find_check(name)
        assert not any(hasattr(m, name) for m in check_catalog.GENERIC_MODULES), name
    generic = check_catalog.generic_checks()
    assert {"chart_identity", "metric_identity", "frenet", "rod_shape", "substitute"} <= set(generic)
    assert not set(generic) & set(check_catalog.problem_checks())


def _mutated(eid, **params):
    """The curations with entry ``eid``'s parameters changed."""
    from dataclasses import replace

    cur = dict(ledger.curations())
    c = cur[eid]
    cur[eid] = replace(c, params=tuple(sorted({**c.param_dict, **params}.items())))
    return cur


def test_an_entry_naming_a_missing_check_is_an_error(monkeypatch):
    """Mutation: eq-147 names 'tube_growht' instead of 'tube_growth'.  The entry is reported as an error
    naming the check -- never skipped, never counted as an erratum of the review -- and the other
    entries still run."""
    bad = _mutated("eq-147", fn="tube_growht")
    c = bad["eq-147"]
    with pytest.raises(AuditError, match="no ledger check 'tube_growht'.*did you mean 'tube_growth'"):
        ledger.evaluate(c, ledger.forms_of(c))
    monkeypatch.setattr(ledger, "curations", lambda: bad)
    results = cli.run(section="IV E")
    errors = [err for _, err in results if err is not None]
    assert [e["id"] for e in errors] == ["eq-147"]
    assert errors[0]["status"] == "error" and "tube_growht" in errors[0]["note"]
    rows = {r.id: r for r, err in results if err is None}
    assert rows["txt-283"].status == "verified" and rows["txt-284"].status == "verified"


@pytest.fixture
def fresh_catalog():
    check_catalog.generic_checks.cache_clear()
    check_catalog.problem_checks.cache_clear()
    yield
    check_catalog.generic_checks.cache_clear()
    check_catalog.problem_checks.cache_clear()


def _problem(pid, checks):
    return registry.Problem(id=pid, title="t", reference="r", checks=checks)


def test_a_check_name_defined_twice_is_an_error(monkeypatch, fresh_catalog):
    def check(forms, params):
        return []

    cases = [((_problem("one", {"chart_identity": check}),), "already one of the audit's generic checks"),
             ((_problem("one", {"new_check": check}), _problem("two", lambda: {"new_check": check})),
              "registered by two problems"),
             ((_problem("one", {"new_check": "not a function"}),), "is a str, not a function")]
    for found, message in cases:
        monkeypatch.setattr(registry, "problems", lambda found=found: found)
        check_catalog.problem_checks.cache_clear()
        with pytest.raises(AuditError, match=message):
            check_catalog.find_check("new_check")
    # a well-formed registration resolves, callable ``checks`` included
    monkeypatch.setattr(registry, "problems", lambda: (_problem("one", lambda: {"new_check": check}),))
    check_catalog.problem_checks.cache_clear()
    assert check_catalog.find_check("new_check") is check and check_catalog.check_owner("new_check") == "one"


@pytest.mark.parametrize("module", ["symgeom.ledger_forms", "symgeom.audit.forms", "symgeom.audit.check_catalog",
                                    "symgeom.audit.entries.factories"])
def test_docstring_examples(module):
    import doctest
    import importlib

    result = doctest.testmod(importlib.import_module(module))
    assert result.attempted and not result.failed
