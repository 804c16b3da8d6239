"""Curation of Appendix A (coordinate transformations) and Appendix B (Green's theorem)."""

from __future__ import annotations

from .factories import MEMBRANE, chart_identity, definition, not_checkable, registered_identity

CURATED = [
    # ---------------------------------------------------------------- App. A
    registered_identity("eq-148", "transformation-law", expect="gcovariant"),
    definition("eq-149", note="chain rule for differentials", context=MEMBRANE),
    registered_identity("eq-150", "transformation-law",
                        note="invariance of ds^2 (follows from eqs. gcovariant and the chain rule)"),
    definition("eq-151", note="definition of a tensor's transformation law", context=MEMBRANE),
    chart_identity("eq-152", [("SUM_c[gu{a}{c}*g{c}{b}]", "delta{a}{b}")], "ab", expect="g-ginv"),
    registered_identity("eq-153", "transformation-law", expect="ginv-covariant"),
    chart_identity("eq-154", [("dot(tu{a}, t{b})", "delta{a}{b}")], "ab", kind="definition",
                   note="the dual basis t^a = g^ab t_b satisfies its definition"),
    definition("eq-155", note="dual basis", context=MEMBRANE),
    chart_identity("txt-299", [("Wv", "SUM_a[Wl{a}*tu{a}]")], kind="identity"),
    chart_identity("txt-300", [("DWu{a}{b}", "dot(tu{b}, D{a}(Wv))")], "ab", notation=(("V", "W"),)),
    chart_identity("txt-301", [("H", "Ku11 + Ku22")], kind="definition",
                   corrected=r"$H=K^{\alpha}_{\ \alpha}/2$", corrected_forms=[("H", "(Ku11 + Ku22)/2")],
                   note="Sec. IV A defines H = K^a_a/2 (txt-152; also 2H = g^ab K_ab in Sec. IV B 2); the factor 1/2 "
                        "is missing here (the invariance argument is unaffected)"),
    # ---------------------------------------------------------------- App. B
    definition("eq-156", note="Stokes' theorem (standard)", context=MEMBRANE, kind="quoted from literature"),
    not_checkable("eq-157.1",
                  "vector identity n.(curl A) = (n x grad).A for a 3D extension of A; the chain ends in eq-157.4/5",
                  kind="identity"),
    not_checkable("eq-157.2", "intermediate operator manipulation (derivatives of an off-surface extension)",
                  kind="identity"),
    not_checkable("eq-157.3", "intermediate operator manipulation (derivatives of an off-surface extension)",
                  kind="identity"),
    chart_identity("eq-157.4", [("(DUl12 - DUl21)/sqrtg", "(D1(Ul2) - D2(Ul1))/sqrtg")], notation=(("A", "U"),),
                   note="(1/sqrt g)(nabla_1 A_2 - nabla_2 A_1) = (1/sqrt g)(d_1 A_2 - d_2 A_1) since Gamma is "
                        "symmetric (A = the generic field U of the check)"),
    definition("eq-157.5", note="the final form of the chain (checked as the right side of eq-157.4)",
               context=MEMBRANE),
    chart_identity("eq-158", [("SUM_a[SUM_b[epsu{a}{b}*DUl{a}{b}]]*sqrtg", "D1(Ul2) - D2(Ul1)")],
                   reading="Stokes' theorem: the integrand eps^ab nabla_a A_b sqrt(g) compared with the curl "
                           "d_1 A_2 - d_2 A_1 of the boundary integrand",
                   notation=(("A", "U"),),
                   note="pointwise: sqrt(g) eps^ab nabla_a A_b = d_1 A_2 - d_2 A_1, so the integral is the planar "
                        "Green theorem in coordinates"),
    registered_identity("eq-159", "green-theorem"),
    registered_identity("txt-311", "green-theorem", kind="derived"),
    registered_identity("eq-160", "green-theorem"),
    definition("txt-306", note="definition of eps^ab", context=MEMBRANE),
    definition("txt-307", note="definition of eps^ab", context=MEMBRANE),
    chart_identity("txt-309", [("SUM_c[SUM_d[g1{c}*g2{d}*epsu{c}{d}]]", "sqrtg")],
                   reading="epsilon_12 written out with its definition epsilon_ab = g_ac g_bd epsilon^cd (txt-308)",
                   note="eps_12 = g_1c g_2d eps^cd = sqrt g"),
]
