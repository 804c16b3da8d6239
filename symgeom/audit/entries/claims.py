"""Curation of the claims in words (``vcl-NN``): what each sentence claims, read from the printed
formulas it quotes or refers to (``claim``: pairs of references, see
:func:`symgeom.audit.printed.claim_forms`), and the check of its content
(:mod:`symgeom.audit.claim_checks`, dimensions, or a problem's check).  Sentences without a
checkable content, or whose content is the inline formula they quote (an entry of its own), say so.
"""

from __future__ import annotations

from .factories import MEMBRANE, curated, not_checkable

ROD = "rod"
#: the typical values of Sec. II (SI): a 50 nm segment of DNA (a/L = 1/50, num-003), SOPC (k, kappa,
#: txt-036, txt-037) on a vesicle of L = 10 um (txt-038)
DNA = {"a": 1e-9, "L": 5e-8}
SOPC = {"k": 0.2, "kappa": 1e-20, "q": 2 * 3.141592653589793 / 1e-5}

CURATED = [
    curated("vcl-01", "claim", "exact", fn="rotating_cylinder", claim=(("zeta_r", "txt-109:1"),), a_is="radius",
            context=ROD, no_dims=True, mutations=("scale", "sign"),
            note="a is the radius: the rotational drag zeta_r = 4 pi eta a^2 (txt-109, as printed) is the Stokes torque "
                 "per length on a cylinder of radius a"),
    curated("vcl-02", "claim", "exact", fn="ratio_small", claim=(("eq-009:0", "eq-009:1"), ("eq-010:0", "eq-010:2")),
            values=DNA, no_dims=True, mutations=("dimension",),
            note="tau_s/tau_b = (a/L)^2 from the printed eqs. (9), (10): 4e-4 for a/L = 1/50"),
    curated("vcl-03", "claim", "exact", fn="ratio_small", claim=(("eq-012:0", "eq-012:1"), ("eq-010:0", "eq-010:2")),
            values=DNA, no_dims=True, mutations=("dimension",),
            note="tau_t/tau_b = (a/L)^2 from the printed eqs. (12), (10) (C ~ A)"),
    curated("vcl-04", "claim", "exact", fn="ratio_order_one", claim=(("eq-012:0", "eq-012:1"), ("eq-009:0", "eq-009:1")),
            no_dims=True, mutations=("dimension",), note="tau_t/tau_s is a pure number (1) by the printed eqs. (12), (9)"),
    not_checkable("vcl-05", "its relation is the inline formula txt-035 (a scaling check)", kind="claim"),
    curated("vcl-06", "claim", "exact", fn="ratio_small", claim=(("eq-016:0", "eq-016:1"), ("eq-017:0", "eq-017:1")),
            values=SOPC, no_dims=True, mutations=("dimension",),
            note="membranes: tau_s/tau_b = kappa q^2/k from the printed eqs. (16), (17), at SOPC values and q = 2 pi/10 um"),
    curated("vcl-07", "claim", "dimensions", claim=(("ell", "0.1"),),
            note="mu/eta (the sentence's formula) is a length"),
    curated("vcl-08", "claim", "dimensions", claim=((0, 1),), context=MEMBRANE,
            note="mu q^2 v and eta q v (the sentence's formulas) are both forces per area"),
    not_checkable("vcl-09", "its relation is the inline formula txt-043", kind="claim"),
    curated("vcl-10", "claim", "exact", fn="pressure_multiplier", claim=(("p", "p_out - p_in"), ("eq-024:0", "eq-024:1")),
            corrected_claim=(("p", "p_in - p_out"), ("eq-024:0", "eq-024:1")), context=ROD, no_dims=True,
            mutations=("sign",),
            corrected="the Lagrange multiplier $p$ identified as the difference in the pressure inside the curve and "
                      "outside the curve",
            note="the term -p dA of the printed eq. (24) is the work of the pressures, (p_in - p_out) dA, so p = p_in - "
                 "p_out (a droplet's inside is at the higher pressure, p = gamma kappa > 0); the words give p_out - p_in"),
    curated("vcl-11", "claim", "exact", fn="rotating_cylinder", claim=(("zeta_r", "txt-109:1"),), a_is="diameter",
            corrected_a_is="radius", corrected_claim=(("zeta_r", "txt-109:1"),), context=ROD, no_dims=True,
            mutations=("scale", "sign"), corrected="where $a$ is the filament radius",
            note="with a the diameter the printed zeta_r = 4 pi eta a^2 (txt-109) would be pi eta d^2 for the radius "
                 "d/2 -- not the Stokes torque 4 pi eta (d/2)^2; a is the radius (Sec. II B: 'a straight rod of radius "
                 "a', vcl-01), and the slender-body logarithm ln(lambda/a) has the radius too"),
    not_checkable("vcl-12", "a qualitative statement; the critical speed is eq-062 (reproduced)", kind="claim"),
    curated("vcl-13", "claim", "dimensions", claim=(("l_t", 0),), dims={"l_t": "length"}, context=ROD,
            corrected="the twist persistence length $C/k_\\mathrm{B}T$", corrected_forms=[("l_t", "C/k_BT")],
            note="a persistence length is a length: with C an energy times a length, k_B T/C is an inverse length; "
                 "by the argument of Sec. II A (l_p ~ A/k_B T) the twist persistence length is C/(k_B T)"),
    not_checkable("vcl-14", "a method (an estimate follows, vcl-15 / txt-124), not a claim", kind="claim"),
    not_checkable("vcl-15", "its relation is the inline formula txt-124 (dimensions)", kind="claim"),
    curated("vcl-16", "claim", "exact", fn="diffusion_constant", claim=((0, "eq-057:0"), ("eq-057:0", "eq-057:1")),
            context=ROD, no_dims=True, mutations=("scale",),
            note="the printed twist equation (57) zeta_r d_t Omega_3 = C Omega_3'' + ... has the diffusion constant "
                 "C/zeta_r"),
    not_checkable("vcl-17", "the mode exp(i sigma t) it refers to is in the previous sentence (|exp(i sigma t)| = "
                            "exp(-Im sigma t) grows for Im sigma < 0: consistent)", kind="claim"),
    not_checkable("vcl-18", "a method (the critical speed follows numerically, eq-062), not a claim", kind="claim"),
    curated("vcl-19", "claim", "dimensions", claim=((0, "tau_b"),), context=ROD,
            corrected="The rigid-body rotation rate $\\chi$ is of the same order of magnitude as the relaxation rate "
                      "for bending", corrected_forms=[("chi", "1/tau_b")],
            note="chi (eq. 63: 22.9 A/(zeta_perp L^4)) is a rate; the bending relaxation TIME tau_b ~ zeta_perp L^4/A "
                 "(txt-116) is its inverse: 'of the same order of magnitude' compares a rate with a time"),
    curated("vcl-20", "claim", "exact", fn="derivative_variable", claim=((2, "txt-180:1"),), context=MEMBRANE,
            no_dims=True, mutations=("scale",),
            corrected="To find $T^{\\alpha\\beta}$, we must differentiate ${\\cal E}$ with respect to $g_{\\alpha\\beta}$",
            corrected_claim=(("K_alphabeta", "txt-180:1"),),
            note="E^ab is defined (txt-180, as printed) as dE/dK_ab, a derivative with respect to K, not g; the "
                 "derivative with respect to g_ab at fixed K_ab is the one of T^ab (eq. Tab), which the sentence "
                 "goes on to compute"),
    curated("vcl-21", "claim", "exact", fn="coefficient_is", claim=((0, "txt-241:1"),), others=("mu", "mu_1", "mu_2"),
            context=MEMBRANE, no_dims=True, mutations=("power",), corrected="If we include the $\\mu_2$ term",
            corrected_claim=(("mu_2", "txt-241:1"),),
            note="the term it refers to, F_n = mu_2 n nabla V_n (txt-241, as printed), has the coefficient mu_2 (the "
                 "sentence itself goes on with mu_2)"),
    curated("vcl-22", "claim", "exact", fn="rod_buckling_sign", claim=(("eq-042:0", "eq-042:1"),), sign="tension",
            corrected_sign="compression", corrected_claim=(("eq-042:0", "eq-042:1"),), context=ROD, no_dims=True,
            mutations=("sign",), corrected="Buckling of a membrane is analogous to the buckling of a rod under "
                                           "compression",
            note="with the printed force F = -A r''' + ... + Lambda r' (eq. 42) a transverse mode grows where "
                 "-A q^4 - Lambda q^2 > 0, i.e. Lambda < -A q^2 < 0: a rod buckles under compression (as the text "
                 "says later, 'analogous to the Euler buckling instability', for negative pressure)"),
    not_checkable("vcl-23", "qualitative; the sign change of the tension with p is vcl-24, the thresholds txt-284, "
                            "txt-292", kind="claim"),
    curated("vcl-24", "claim", "exact", fn="tension_threshold", claim=(("0.0", "0.1"),), context=MEMBRANE, no_dims=True,
            corrected="The cylinder stretches or compresses, depending on whether $p>p_0$ or $p<p_0$",
            corrected_forms=[("p", "-kappa/(2*a**3)")],
            note="gamma = p a + kappa/(2a^2) (normal balance, eq. gispk corrected) changes sign at p_0 = -kappa/(2a^3) "
                 "(txt-258), the initial state, not at p = 0: for p_0 < p < 0 the cylinder is stretched"),
    not_checkable("vcl-25", "its relations are the inline formulas txt-284 and txt-285", kind="claim"),
    not_checkable("vcl-26", "its relation is the inline formula txt-292", kind="claim"),
]
