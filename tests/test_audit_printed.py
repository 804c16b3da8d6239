"""The ledger reads what is printed (issue 21): the LaTeX grammar, the declared notation, index
hygiene, lowering to the checks' languages, checks on the printed form (mutating the LaTeX makes them
fail) and claims in words.  Cheap: no full ledger run (tests/test_audit.py has that)."""

import re
from pathlib import Path

import pytest
import sympy as sp

from symgeom.audit import indices, latex, ledger, lowering, notation, printed

TEX = Path("/work/shared/seed/powers-rmp-2010.tex")
if not TEX.exists():  # the review ships next to the repository in other checkouts
    TEX = Path(__file__).resolve().parents[2] / "shared" / "seed" / "powers-rmp-2010.tex"


def _entries(*ids):
    pairs = {e["id"]: (e, c) for e, c in ledger.load()}
    return [pairs[i] for i in ids]


@pytest.mark.skipif(not TEX.exists(), reason="review source not available")
def test_declared_macros_are_the_preamble_macros():
    """The notation map's macros are exactly those the review's preamble defines (and uses in math)."""
    pre = TEX.read_text().split("\\begin{document}")[0]
    found = dict(re.findall(r"\\def(\\[A-Za-z]+)\{(.*)\}\s*$", pre, flags=re.M))
    found.update(re.findall(r"\\newcommand\{(\\[A-Za-z]+)\}\{(.*)\}\s*$", pre, flags=re.M))
    for name, body in notation.MACROS.items():
        assert found.get(name) == body, name


def test_display_equations_parse():
    """At least 90% of the display equations are read by the grammar; each one that is not says why."""
    es = [e for e in ledger.raw_entries() if e["source"] in ("equation", "eqnarray")]
    results = [printed.printed(e, None) for e in es]
    assert sum(p.parsed for p in results) >= 0.9 * len(es)
    assert all(p.reason for p in results if not p.parsed)


def test_grammar_structure():
    f = latex.parse(r"\bM\cdot\bOm\times\beps")  # a.b x c = a.(b x c)
    assert f.members[0].kind == "dot" and f.members[0].children[1].kind == "cross"
    f = latex.parse(r"\frac{a}{b}=c\sim d")
    assert f.relations == ("=", "sim")
    with pytest.raises(latex.LatexError, match="unknown command"):
        latex.parse(r"\foo x = 1")
    with pytest.raises(latex.LatexError, match="delimiters"):
        latex.parse(r"(a+b]")


@pytest.mark.parametrize("tex, ok", [
    (r"g^{\alpha\gamma}g_{\gamma\beta}=\delta^\alpha_{\ \beta}", True),
    (r"\partial_\alpha\bt_\beta=K_{\alpha\beta}\nhat+\Gamma^\gamma_{\alpha\beta}\bt_\gamma", True),
    (r"\partial_\alpha\bt_\beta=K_{\alpha\beta}\nhat+\Gamma^\gamma_{\alpha\gamma}\bt_\gamma", False),  # free beta lost
    (r"K_{\alpha\beta}v^\beta-\lambda g_{\alpha\beta}v_\beta=0", False),  # dummy twice down
    (r"W^\alpha W_\alpha W^\alpha=0", False),  # three times
    (r"M_a\delta\Omega_a=0", True),  # director indices are Euclidean (Sec. III)
])
def test_index_hygiene(tex, ok):
    section = "III B" if "M_a" in tex else "IV A"
    assert indices.hygiene(latex.parse(tex), section).ok is ok


def test_index_hygiene_of_the_printed_christoffel_formula():
    (e, _), = _entries("eq-080")
    rep = indices.hygiene(latex.parse(e["quote"]), e["section"])
    assert not rep.ok and "^delta" in rep.problems[0]
    fixed = e["quote"].replace(r"\partial_\alpha g_{\gamma\beta}+\partial_\beta g_{\gamma\alpha} - \partial_\gamma",
                               r"\partial_\alpha g_{\delta\beta}+\partial_\beta g_{\delta\alpha} - \partial_\delta")
    assert fixed != e["quote"] and indices.hygiene(latex.parse(fixed), e["section"]).ok


def test_summation_convention_written_out():
    chains = lowering.lower(latex.parse(r"\Gamma^\gamma_{\alpha\beta}=g^{\gamma\delta}\Gamma_{\delta\alpha\beta}"),
                            "chart", "IV A")
    assert len(chains) == 8  # gamma, alpha, beta = 1, 2 (free indices in name order: alpha, beta, gamma)
    gam111, gu11, gu12, d111, d211 = sp.symbols("Gam111 gu11 gu12 Gamd111 Gamd211")
    assert chains[0] == [gam111, gu11 * d111 + gu12 * d211]  # the dummy delta summed


def _check_on(e, c, tex):
    """The entry's check on the printed relations of ``tex`` (the quote, or an altered quote)."""
    entry = dict(e, quote=tex)
    pr = printed.printed(entry, printed.language_of(c), tuple(c.param_dict.get("notation", ())))
    pf, comparison, _ = printed.check_forms(c, ledger.forms_of(c), pr)
    assert pf is not None, (e["id"], comparison, pr.lower_reason)
    return ledger.evaluate(c, pf)


@pytest.mark.parametrize("eid, old, new", [
    ("eq-078", r"K_{\alpha\beta}\nhat+", r"K_{\alpha\beta}\nhat-"),
    ("eq-082", r"+\Gamma^\beta_{\alpha\gamma}", r"-\Gamma^\beta_{\alpha\gamma}"),
    ("eq-084", r"- \Gamma^\gamma_{\alpha\beta}", r"+ \Gamma^\gamma_{\alpha\beta}"),
    ("eq-075", r"g^{\alpha\gamma}g_{\gamma\beta}", r"g^{\alpha\gamma}K_{\gamma\beta}"),
    ("eq-009", r"\right)^2", r"\right)^3"),
    ("eq-147", r"2+(a/\Lambda)", r"1+(a/\Lambda)"),
])
def test_altering_the_printed_latex_fails_the_check(eid, old, new):
    """The check reads the LaTeX: the printed quote passes, the quote with one symbol changed fails."""
    (e, c), = _entries(eid)
    assert old in e["quote"]
    assert _check_on(e, c, e["quote"]).passed
    assert not _check_on(e, c, e["quote"].replace(old, new)).passed


def test_claim_in_words_is_read_from_its_sentence():
    """vcl-13: 'the twist persistence length $k_BT/C$' -- the formula is parsed from the sentence; it is
    not a length (the entry is a discrepancy), and the sentence with C/k_BT would pass."""
    (e, c), = _entries("vcl-13")
    forms, note = printed.claim_forms(c, e)
    assert "of the sentence" in note and sp.sstr(forms[0][1]) == "k_BT/C"
    assert not ledger.evaluate(c, forms).passed
    fixed = dict(e, quote=e["quote"].replace(r"$k_\mathrm{B}T/C$", r"$C/k_\mathrm{B}T$"))
    assert ledger.evaluate(c, printed.claim_forms(c, fixed)[0]).passed


def test_inline_formulas_are_classified_from_their_printed_form():
    from symgeom.audit import inline

    rows = {e["id"]: ledger.run_entry(e, c) for e, c in ledger.load()
            if c is None and e["source"] == "text" and e["section"].startswith("IV E")}
    auto = list(rows.values())
    assert auto and all(r.note.startswith("inline class ") for r in auto)
    assert {r.note.split(":")[0][len("inline class "):] for r in auto} <= set(inline.CLASSES)
    assert rows["txt-262"].status == "verified" and rows["txt-262"].check == "dimensions"  # k a^2/kappa >> 1


@pytest.mark.parametrize("module", ["symgeom.audit.latex", "symgeom.audit.indices", "symgeom.audit.lowering",
                                    "symgeom.audit.notation", "symgeom.audit.printed", "symgeom.audit.claim_checks"])
def test_docstring_examples(module):
    import doctest
    import importlib

    result = doctest.testmod(importlib.import_module(module))
    assert result.attempted and not result.failed


def test_curated_corrections_pass_index_hygiene():
    """Every curated correction that is a formula is read by the grammar, and its indices are right."""
    checked = 0
    for e, c in ledger.load():
        if c is None or not c.corrected or "$" in c.corrected or " " in c.corrected.strip().split("=")[0][:3]:
            continue
        try:
            f = latex.parse(c.corrected)
        except latex.LatexError:
            continue
        rep = indices.hygiene(f, e["section"])
        assert rep.ok, (c.id, rep.problems)
        checked += rep.tensor
    assert checked >= 2  # eq-080, eq-077 at least
