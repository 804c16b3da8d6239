"""Curation of Sec. IV (membranes).

Geometry (IV A) is transcribed in the component placeholders of
:mod:`symgeom.audit.surface_checks` and checked exactly on the Monge chart (h(x, y) unknown), with
``{a}`` templates over a, b, ... = 1, 2 and ``SUM_d[...]`` for repeated indices.  The stress and
force of Guven's method (IV B), the viscous force (IV D) and the moving-surface kinematics (IV C)
belong to the membrane/moving layers and are checked by their registered identities.
"""

from __future__ import annotations

from ._base import C, D, N, R

MEM = "membrane"


def G(id, forms, index=(), note="", kind="identity", chart="monge", expect="", **kw):
    """An exact identity on a chart (default Monge)."""
    return C(id, kind, "exact", forms, fn="chart_identity", index=tuple(index), chart=chart, note=note,
             context=MEM, no_dims=True, expect=expect, **kw)


def M(id, forms, index=(), note="", kind="identity", expect="", **kw):
    """An exact identity of 2x2 metric algebra (symbolic g_ab, dg_ab, K_ab)."""
    return C(id, kind, "exact", forms, fn="metric_identity", index=tuple(index), note=note, context=MEM,
             no_dims=True, expect=expect, **kw)


CURATED = [
    # ---------------------------------------------------------------- IV A stationary surfaces
    D("eq-064", note="first fundamental form", context=MEM, expect="fff"),
    G("eq-065", [("g{a}{b}", "dot(D{a}(r), D{b}(r))")], "ab", kind="definition",
      note="the chart's metric is this definition"),
    D("eq-066", note="unit normal (symgeom's convention)", context=MEM),
    G("eq-067", [("dot(n, cross(t1, t2))", "sqrtg")], note="n . (t_1 x t_2) = sqrt(g)"),
    G("eq-068", [("(dot(D{a}(n), t{b}) + dot(D{b}(n), t{a}))/2", "-K{a}{b}")], "ab",
      note="symmetric part of dn.dr = -K_ab dxi^a dxi^b"),
    G("eq-069", [("K{a}{b}", "-dot(D{a}(n), t{b})")], "ab", kind="definition",
      note="agrees with symgeom's K_ab = n . d_a d_b r", expect="Kab"),
    G("eq-070", [("dot(D{a}(n), t{b})", "-dot(n, D{a}(t{b}))"), ("-dot(n, D{a}(t{b}))", "-dot(n, D{b}(t{a}))"),
                 ("-dot(n, D{b}(t{a}))", "dot(D{b}(n), t{a})")], "ab", expect="ndotdt"),
    R("eq-071.1", "normal-curvature", kind="derived"),
    R("eq-071.2", "normal-curvature", kind="derived"),
    R("eq-072", "normal-curvature", kind="derived", expect="normalcurvature"),
    D("eq-073", note="Lagrange function for the extreme normal curvatures", context=MEM),
    R("eq-074", "normal-curvature", kind="derived", expect="extremevalues"),
    R("txt-148", "normal-curvature", kind="derived"),
    G("txt-150", [("((K11 - lam*g11)*(K22 - lam*g22) - (K12 - lam*g12)**2)/detg", "lam**2 - 2*H*lam + KG")],
      note="det(K_ab - lam g_ab) = g (lam^2 - 2 H lam + K) identically in lam: its roots are the eigenvalues of "
           "K^a_b (the principal curvatures)", kind="derived"),
    G("eq-075", [("SUM_c[gu{a}{c}*g{c}{b}]", "delta{a}{b}")], "ab"),
    G("eq-076", [("Ku{a}{b}", "SUM_c[gu{a}{c}*K{c}{b}]")], "ab", kind="definition",
      note="symgeom's shape operator is this definition"),
    G("eq-077", [("D{a}(n)", "-(SUM_b[Kdu{a}{b}*t{b}])")], "a", expect="Weingarten"),
    G("txt-152", [("H", "(Ku11 + Ku22)/2")], kind="definition", note="symgeom's convention (docs/conventions.md)"),
    G("txt-153", [("KG", "Ku11*Ku22 - Ku12*Ku21")], kind="definition"),
    C("txt-154", "identity", "exact", [("circumference", "2*pi*R*(1 - K*R**2/6)")], fn="geodesic_circle",
      context=MEM, note="on a sphere of radius rho (K = 1/rho^2) the geodesic circle of radius R has "
                        "C = 2 pi rho sin(R/rho); expanded to O(R^3)"),
    C("clm-05", "identity", "exact", [("H_cyl", "1/(2*a)"), ("H_sph", "1/R")], fn="chart_mean_curvatures",
      context=MEM, no_dims=True,
      note="magnitudes, with the INWARD normal; with symgeom's outward normal (and the review's own later "
           "H = -1/(2a) for the tube) both are negative. The plane's H = 0 is not mutation-testable and is "
           "checked in tests"),
    C("clm-06", "identity", "exact", [("KG", "k1*k2")], fn="chart_identity", chart="monge", context=MEM, no_dims=True),
    D("txt-141", [("g11*g22", "g12*g21")], note="determinant", context=MEM, kind="definition", no_dims=True),
    G("txt-143", [("K12", "K21")], note="K_ab symmetric"),
    G("txt-158", [("K12", "K21")], note="K_ab symmetric"),
    G("txt-156", [("Gam{c}{a}{b}", "Gam{c}{b}{a}")], "abc"),
    G("txt-159", [("K{a}{b}", "dot(n, D{a}(D{b}(r)))")], "ab", kind="definition"),
    G("txt-171", [("K{a}{b}", "dot(n, D{a}(D{b}(r)))")], "ab", kind="definition"),
    G("eq-078", [("D{a}(t{b})", "K{a}{b}*n + SUM_c[Gam{c}{a}{b}*t{c}]")], "ab", expect="dadtb"),
    C("fig-05", "identity", "exact", [("z_quad", "SUM_a[SUM_b[K{a}{b}*dxi{a}*dxi{b}]]")], fn="height_over_tangent_plane",
      context=MEM, no_dims=True,
      corrected=r"$h\approx\frac{1}{2}K_{\alpha\beta}\Delta\xi^\alpha\Delta\xi^\beta$",
      corrected_forms=[("z_quad", "SUM_a[SUM_b[K{a}{b}*dxi{a}*dxi{b}]]/2")],
      note="Taylor: z = (1/2) K_ab(0) dxi^a dxi^b + O(dxi^3) over the tangent plane (the second fundamental form "
           "at the point equals the Hessian of the height); the factor 1/2 is missing"),
    G("eq-079", [("D{a}(g{b}{c})", "D{a}(dot(t{b}, t{c}))"),
                 ("D{a}(dot(t{b}, t{c}))", "SUM_d[Gam{d}{a}{b}*g{d}{c}] + SUM_d[Gam{d}{a}{c}*g{d}{b}]")], "abc",
      expect="Ggab"),
    G("eq-080", [("Gam{c}{a}{b}", "SUM_d[gu{c}{d}/2*(D{a}(g{d}{b}) + D{b}(g{d}{a}) - D{d}(g{a}{b}))]")], "abc",
      expect="Christoffel"),
    G("eq-081", [("D{a}(Wv)", "SUM_b[D{a}(W{b})*t{b}] + SUM_b[SUM_c[W{b}*Gam{c}{a}{b}*t{c}]] + SUM_b[W{b}*K{a}{b}]*n")],
      "a"),
    G("eq-082", [("DWu{a}{b}", "D{a}(W{b}) + SUM_c[Gam{b}{a}{c}*W{c}]")], "ab", kind="definition",
      note="agrees with symgeom's Tensor.covariant_derivative"),
    G("eq-083", [("D{a}(SUM_b[Ul{b}*W{b}])", "SUM_b[DUl{a}{b}*W{b}] + SUM_b[Ul{b}*DWu{a}{b}]")], "a",
      expect="leibnitzUW"),
    G("eq-084", [("DWl{a}{b}", "D{a}(Wl{b}) - SUM_c[Gam{c}{a}{b}*Wl{c}]")], "ab"),
    G("eq-085", [("D{a}(t{b}) - SUM_c[Gam{c}{a}{b}*t{c}]", "K{a}{b}*n")], "ab", expect="Dt"),
    G("eq-086", [("DKm{a}{b}{c}", "D{a}(Ku{b}{c}) + SUM_d[Gam{b}{a}{d}*Ku{d}{c}] - SUM_d[Gam{d}{a}{c}*Ku{b}{d}]")],
      "abc", kind="definition", note="agrees with symgeom's covariant derivative of K^b_c"),
    G("eq-087", [("D{a}(g{b}{c}) - SUM_d[Gam{d}{a}{b}*g{d}{c}] - SUM_d[Gam{d}{a}{c}*g{b}{d}]", "0")], "abc",
      expect="DgIs0"),
    G("eq-088", [("D1(D2(Wv)) - D2(D1(Wv))", "0")], note="partial derivatives of Cartesian components commute",
      kind="identity"),
    G("eq-089.1", [("DDW{a}{b}{c} - DDW{b}{a}{c}", "SUM_d[(Ku{c}{a}*K{b}{d} - Ku{c}{b}*K{a}{d})*W{d}]")], "abc",
      expect="gauss"),
    G("eq-089.2", [("DK{a}{b}{c}", "DK{b}{a}{c}")], "abc", expect="codazzi"),
    G("eq-090.1", [("DDW121 - DDW211", "KG*Wl2")], expect="simpleGC"),
    G("eq-090.2", [("DDW122 - DDW212", "-KG*Wl1")], expect="simpleGC2"),
    G("eq-091", [("SUM_a[DWu{a}{a}]", "1/sqrtg*SUM_a[D{a}(sqrtg*W{a})]")]),
    G("eq-092", [("SUM_a[W{a}*D{a}(f)]", "-SUM_a[DWu{a}{a}]*f + 1/sqrtg*SUM_a[D{a}(sqrtg*W{a}*f)]")],
      note="pointwise identity of the integrands (nabla_a(V^a f) = (1/sqrt g) d_a(sqrt g V^a f))",
      expect="intbyparts"),
    R("eq-093", "green-theorem", expect="greentext"),
    D("txt-172", note="area element", context=MEM),
    D("txt-173", note="conormal", context=MEM),
    G("txt-165", [("dot(Uv, Wv)", "SUM_a[Ul{a}*W{a}]")]),
    G("txt-168", [("D{a}(Wv)", "SUM_b[DWu{a}{b}*t{b}] + SUM_b[W{b}*K{a}{b}]*n")], "a"),
    # ---------------------------------------------------------------- IV B energies and forces
    D("eq-094", [("E", "kappa/2*Integral((2*H)**2, dS) + kappabar*Integral(K, dS)")], context=MEM,
      expect="helf-can"),
    C("unit-07", "definition", "dimensions", [("E", "kappa/2*Integral((2*H)**2, dS) + kappabar*Integral(K, dS)")],
      context=MEM, dims={"kappa": "energy", "kappabar": "energy"}),
    D("eq-095", note="virtual work", context=MEM),
    D("eq-096.1", note="Guven's Lagrange functional", context=MEM),
    D("eq-096.2", context=MEM), D("eq-096.3", context=MEM), D("eq-096.4", context=MEM, expect="LagMults"),
    R("eq-097", "f-bend", kind="derived", note="f = nabla_a F^a; checked with the bending stress and force"),
    R("eq-098", "green-theorem"),
    D("eq-099", note="definition of the functional derivative", context=MEM),
    R("eq-100", "f-bend-stress", kind="derived"),
    R("eq-101.1", "f-bend-stress", kind="derived", expect="lambdaperp"),
    R("eq-101.2", "f-bend-stress", kind="derived", expect="lambdan"),
    R("eq-102", "f-bend-stress", kind="derived"),
    C("eq-103", "identity", "exact", [("log(detg)", "log(exptrlog)")], fn="logdet", context=MEM, no_dims=True,
      note="log det g = tr log g, numerically on random SPD matrices"),
    M("eq-104", [("delta_g", "detg*SUM_a[SUM_b[gu{a}{b}*dg{a}{b}]]")]),
    M("txt-181", [("delta_sqrtg", "SUM_a[SUM_b[gu{a}{b}*dg{a}{b}]]*sqrtg/2")], kind="derived"),
    M("eq-105", [("dgu{a}{b}", "-SUM_c[SUM_d[gu{a}{c}*dg{c}{d}*gu{d}{b}]]")], "ab", expect="dgab"),
    R("eq-106", "f-bend-stress", kind="derived", expect="Tab"),
    M("eq-107", [("T{a}{b}", "2/sqrtg*dsqrtgE_dg{a}{b}")], "ab", kind="derived",
      note="equals eq. Tab (g^ab E + 2 dE/dg_ab) for E = kappa/2 (g^ab K_ab)^2 + gamma, symmetric derivative"),
    R("eq-108", "f-bend-stress", kind="derived"),
    R("eq-109", "soap-film", kind="derived", expect="soapstress"),
    G("eq-110", [("1/sqrtg*SUM_a[D{a}(sqrtg*gamma*SUM_b[gu{a}{b}*t{b}])]",
                  "2*gamma*H*n + SUM_a[SUM_b[D{a}(gamma)*gu{a}{b}*t{b}]]")], kind="derived",
      note="nabla_a F^a of eq. soapstress for a non-uniform gamma(x, y) on the Monge chart", expect="fsoap"),
    M("eq-111", [("dgu_dg{a}{b}{c}{d}", "-gu{a}{c}*gu{b}{d}/2 - gu{a}{d}*gu{b}{c}/2")], "abcd",
      note="symmetric-derivative convention (off-diagonal components halved)"),
    R("eq-112", "f-bend-stress", kind="derived", expect="Fabend"),
    R("eq-113", "f-bend", kind="derived", expect="fmembrane"),
    R("txt-193", "direct-variation", kind="derived"),
    D("eq-114", note="an infinitesimal reparametrisation", context=MEM),
    M("txt-197", [("p_2d_from_area", "-(Es - phi*dEs_dphi)")], kind="derived",
      note="p_2d = -dE_s/dA at fixed number phi A, for E_s = k/2 (phi/phi_0 - 1)^2"),
    M("txt-199", [("delta_phi", "-SUM_a[SUM_b[gu{a}{b}*dg{a}{b}]]*phi/2")], kind="derived"),
    M("eq-115", [("delta_Es_density", "-sqrtg*SUM_a[SUM_b[gu{a}{b}*dg{a}{b}]]*p_2d*sqrtg/2")], kind="derived",
      corrected=r"\delta E_\mathrm{s}=-\int\frac{1}{2}g^{\alpha\beta}\delta g_{\alpha\beta}p_{2\mathrm{d}}\dd S",
      corrected_forms=[("delta_Es_density", "-SUM_a[SUM_b[gu{a}{b}*dg{a}{b}]]*p_2d*sqrtg/2")],
      note="the integrand per d^2 xi of delta int E_s(phi) dS with delta(sqrt g phi) = 0 is "
           "-(1/2) g^ab dg_ab p_2d sqrt g: the printed sqrt(g) is one too many (dS already contains it)"),
    R("txt-201", "stretching-force", kind="derived"),
    G("txt-202", [("1/sqrtg*SUM_a[D{a}(sqrtg*(-f)*SUM_b[gu{a}{b}*t{b}])]",
                   "-2*f*H*n - SUM_a[SUM_b[D{a}(f)*gu{a}{b}]]*t")], kind="derived",
      corrected=r"\beff_\mathrm{s}=-2p_{2\mathrm{d}}H\nhat-(\partial_{\alpha}p_{2\mathrm{d}})g^{\alpha\beta}\bt_\beta",
      corrected_forms=[("1/sqrtg*SUM_a[D{a}(sqrtg*(-f)*SUM_b[gu{a}{b}*t{b}])]",
                        "-2*f*H*n - SUM_a[SUM_b[D{a}(f)*gu{a}{b}*t{b}]]")],
      note="typo: the tangent vector lacks its index beta (as printed, t is a free vector and the equation "
           "cannot hold); with p_2d(x, y) (f in the check) the force is nabla_a(-p_2d g^ab t_b)"),
    M("txt-205", [("p_2d_linear", "k*phi_1/phi_0")], kind="derived"),
    C("eq-116", "derived", "exact", [("F_s", "-(k*phi_1/phi_0)*G_t"), ("F_s", "-gamma*G_t")], fn="substitute",
      subs=[("F_s", "-p_2d*G_t"), ("p_2d", "k*phi_1/phi_0"), ("gamma", "-p_2d"), ("p_2d", "k*phi_1/phi_0")],
      context=MEM, no_dims=True,
      corrected=r"\mathbf{F}^\alpha_\mathrm{s}=- \left(k\phi_1/\phi_0\right)g^{\alpha\beta}\bt_\beta "
                r"=\gamma g^{\alpha\beta}\bt_\beta",
      corrected_forms=[("F_s", "-(k*phi_1/phi_0)*G_t"), ("F_s", "gamma*G_t")],
      note="G_t stands for g^ab t_b. With gamma = -p_2d (as stated) F_s = -p_2d g t = +gamma g t, like the soap "
           "film (and the text: 'pressure acts like a negative tension'); the printed -gamma has the wrong sign",
      expect="Fas"),
    D("txt-210", [("gamma", "kappa/2*(2*H)**2")], context=MEM, note="energy density of the tubule"),
    D("txt-211", note="K = 0 on the cylinder (symgeom: gaussian_curvature of the cylinder chart is 0; tested)",
      context=MEM),
    G("txt-212", [("H", "-1/(2*a)")], chart="cylinder", kind="derived",
      note="outward normal; the chart's radius is a (R in the text)"),
    C("eq-117", "derived", "exact", [("-gamma/R + kappa/(2*R**3)", "0")], fn="cylinder_balance", solve="normal",
      context=MEM, note="normal component of f_film + f_bend (eqs. fsoap, fmembrane) on the cylinder"),
    C("txt-214", "derived", "exact", [("R", "sqrt(kappa/(2*gamma))")], fn="solve",
      equation=("-gamma/R + kappa/(2*R**3)", "0"), unknown="R", context=MEM),
    G("txt-218", [("g11", "a**2"), ("g22", "1")], chart="cylinder", kind="derived",
      note="g_12 = 0 is tested separately (a zero is not mutation-testable)"),
    G("txt-219", [("K11", "-a")], chart="cylinder", kind="derived", note="outward normal (K_zz = K_phiz = 0)"),
    C("txt-220", "derived", "exact", [("Fz", "2*gamma*zhat")], fn="tubule_stress", equilibrium=True, context=MEM,
      no_dims=True, note="F^z = (gamma + kappa/(2R^2)) z_hat from eqs. soapstress + Fabend, = 2 gamma z_hat at R^2 = "
                         "kappa/(2 gamma)"),
    C("txt-221", "derived", "exact", [("Fphi_p", "(gamma - kappa/(2*a**2))*phihat")], fn="tubule_stress",
      context=MEM, no_dims=True,
      note="the force per length across a line of constant phi is F^alpha p_alpha = R F^phi (p_phi = R): "
           "(gamma - kappa/(2R^2)) phi_hat, zero at equilibrium; the printed F^phi is this physical component"),
    C("clm-07", "derived", "dimensions", [("F", "4*pi*gamma")], context=MEM,
      corrected="the force required to hold the tether in equilibrium is $4\\pi\\gamma R\\hat\\mathbf{z}$ "
                "($=2\\pi\\sqrt{2\\kappa\\gamma}\\,\\hat\\mathbf{z}$)",
      corrected_forms=[("F", "4*pi*gamma*R")],
      note="F^z = 2 gamma z_hat is a force per length (txt-220); integrated over the circumference 2 pi R it gives "
           "4 pi gamma R = 2 pi sqrt(2 kappa gamma); 4 pi gamma is not a force"),
    N("fig-06", "verbal caption (the stresses F^z, F^phi are txt-220, txt-221)", kind="definition"),
    R("txt-145", "normal-curvature", kind="definition"),
    R("txt-186", "soap-film", kind="derived"),
    R("txt-187", "soap-film", kind="derived"),
    G("txt-191", [("(SUM_a[SUM_b[gu{a}{b}*K{a}{b}]])**2", "(2*H)**2")], kind="definition",
      note="g^ab K_ab = 2H, so this is (kappa/2)(2H)^2 of eq. helf-can"),
    R("txt-200", "stretching-force", kind="derived"),
    # ---------------------------------------------------------------- IV C moving surfaces
    D("eq-118", note="velocity in material coordinates", context=MEM),
    D("eq-119", note="surface-fixed coordinates", context=MEM, expect="fixedframe"),
    D("eq-120", context=MEM), D("eq-121", context=MEM), D("eq-122", note="definition of the strain rate", context=MEM),
    R("eq-123", "strain-rate", expect="extrinsicSab"),
    R("eq-124", "strain-rate", expect="strainrate"),
    R("txt-230", "rigid-motion-strain"),
    D("eq-125", note="convected coordinates", context=MEM), D("eq-126", note="chain rule", context=MEM),
    R("txt-233", "continuity", kind="derived"),
    R("txt-234", "continuity", kind="derived"),
    R("eq-127", "continuity", expect="GdG"),
    R("eq-128", "continuity"),
    R("eq-129", "continuity", expect="ContEqn"),
    R("eq-130", "continuity-surface-fixed", expect="ContEqnII",
      note="holds in surface-fixed coordinates (eq. fixedframe) only"),
    R("eq-131", "incompressibility", expect="VVn"),
    R("txt-235", "incompressibility"), R("txt-236", "incompressibility"), R("txt-237", "incompressibility"),
    # ---------------------------------------------------------------- IV D dynamics
    D("eq-132", note="general linear viscous stress", context=MEM),
    D("eq-133", note="isotropic viscosity tensor", context=MEM),
    C("txt-238", "derived", "exact", [("Tvis{a}{b}", "2*mu*Su{a}{b}")], fn="viscous_stress_tensor", index=("a", "b"),
      context=MEM, no_dims=True, note="B^abcd S_cd with S^c_c = 0 (symbolic metric)"),
    R("eq-134", "viscous-force", expect="totmemvisstr"),
    R("eq-135.1", "viscous-force"), R("eq-135.2", "viscous-force"), R("eq-135.3", "viscous-force", expect="fvisint"),
    R("txt-239", "viscous-force"), R("txt-240", "viscous-force"),
    N("txt-241", "a term of the literature the review rejects (Buzza 2002); no equation to check",
      kind="quoted from literature"),
    N("txt-242", "a physical conclusion (frame invariance); typo: the transverse viscosity was introduced as mu_2, "
                 "so mu_1 = 0 should read mu_2 = 0", kind="derived"),
    D("eq-136", note="dissipation", context=MEM), D("eq-137", note="Newtonian stress", context=MEM),
    D("eq-138", note="force balance", context=MEM),
    C("txt-246", "derived", "exact", [("H", "(h_xx + h_yy)/2")], fn="monge_linear", quantity="H", context=MEM,
      no_dims=True),
    C("eq-139", "derived", "exact", [("fbend_n", "-kappa*(z_xxxx + 2*z_xxyy + z_yyyy)")], fn="monge_linear",
      quantity="fbend_n", context=MEM, no_dims=True,
      note="first-order normal component of eq. fmembrane on the Monge chart (-kappa nabla^4 z)", expect="ftot"),
    C("eq-140.1", "derived", "exact", [("u_x", "-q*z*hdot*exp(I*q*x - q*z)"), ("u_x", "-q*z*hdot*exp(I*q*x + q*z)")],
      fn="ripple_stokes", role="u_x", context=MEM, no_dims=True,
      corrected=r"u_x^\pm=-\mathrm{i}qz{\dot h}\mathrm{e}^{\mathrm{i}qx\mp qz}",
      corrected_forms=[("u_x", "-I*q*z*hdot*exp(I*q*x - q*z)"), ("u_x", "-I*q*z*hdot*exp(I*q*x + q*z)")],
      note="with the printed u_x, div u = -q^2 z hdot (1 + i) e^{iqx -+ qz} != 0; the factor i is missing "
           "(check: incompressibility, Stokes, no-slip with the other two fields as solved)"),
    C("eq-140.2", "derived", "exact", [("u_z", "hdot*(1 + q*z)*exp(I*q*x - q*z)"), ("u_z", "hdot*(1 - q*z)*exp(I*q*x + q*z)")],
      fn="ripple_stokes", role="u_z", context=MEM, no_dims=True),
    C("eq-140.3", "derived", "exact", [("p", "2*eta*q*hdot"), ("p", "-2*eta*q*hdot")], fn="ripple_stokes", role="p",
      context=MEM, no_dims=True,
      corrected=r"p^\pm=\pm2\eta q{\dot h}\mathrm{e}^{\mathrm{i}qx\mp qz}",
      corrected_forms=[("p", "2*eta*q*hdot*exp(I*q*x - q*z)"), ("p", "-2*eta*q*hdot*exp(I*q*x + q*z)")],
      note="the pressure must carry the mode factor e^{iqx -+ qz} (a constant pressure does not balance "
           "eta lap u); its value at z = 0 is what enters sigma_zz"),
    C("txt-250", "derived", "exact", [("jump", "-4*eta*q*hdot*exp(I*q*x)")], fn="ripple_stress_jump", context=MEM,
      no_dims=True),
    C("eq-141", "derived", "exact", [("hdot", "-kappa*q**3/(4*eta)*h")], fn="solve",
      equation=("-4*eta*q*hdot - kappa*q**4*h", "0"), unknown="hdot", context=MEM,
      note="eq. ftot with the stress jump txt-250 and nabla^4 z = q^4 z"),
    # ---------------------------------------------------------------- IV E tube
    G("txt-257", [("H", "-1/(2*a)")], chart="cylinder", kind="derived"),
    C("txt-258", "derived", "exact", [("p_0", "-kappa/(2*a**3)")], fn="cylinder_balance", solve="p", context=MEM),
    C("eq-142", "derived", "exact", [("gamma", "p + kappa/(2*a**3)")], fn="cylinder_balance", solve="gamma",
      context=MEM, corrected=r"\gamma=pa+\kappa/(2a^2)", corrected_forms=[("gamma", "p*a + kappa/(2*a**2)")],
      note="normal balance p + 2 gamma H + kappa/(2a^3) = 0 with H = -1/(2a) gives gamma = p a + kappa/(2a^2); "
           "the printed form is dimensionally inconsistent (a tension equated to a pressure)", expect="gispk"),
    C("txt-265", "derived", "exact", [("H", "-(1/a + h/a**2 + h_zz)/2")], fn="tube_linear", quantity="H",
      context=MEM, no_dims=True,
      corrected=r"$H\approx-(1/a-h/a^2-h'')/2$", corrected_forms=[("H", "-(1/a - h/a**2 - h_zz)/2")],
      note="outward normal, H = -1/(2a) for the unperturbed tube (the review's convention): a bulge (h > 0) "
           "flattens the azimuthal curvature (+h/a^2) and h'' enters with + sign; the printed signs of both "
           "first-order terms are wrong (symgeom.geometry.charts.perturbed_tube linearised)"),
    C("txt-266", "derived", "exact", [("K", "-h_zz/a")], fn="tube_linear", quantity="K", context=MEM, no_dims=True),
    D("eq-143", note="normal force balance", context=MEM),
    C("eq-144", "derived", "exact", [("I*q*V_z", "-hdot/a")], fn="tube_continuity", context=MEM, no_dims=True),
    R("eq-145", "tube-normal-force", note="linearised normal forces (stability layer)"),
    C("txt-271", "derived", "dimensions", [("kappa/a**4", "kappa*(q**4*a**2 + pbar*q**2*a**2 + 1 - pbar)/a**4")],
      context=MEM,
      corrected=r"\mathcal{E}(q)=\kappa(q^4a^4+\bar{p}q^2a^2+1-\bar{p})/a^4",
      corrected_forms=[("kappa/a**4", "kappa*(q**4*a**4 + pbar*q**2*a**2 + 1 - pbar)/a**4")],
      note="q^4 a^2 is an inverse area while the other terms in the bracket are pure numbers; the later "
           "statement (txt-283, eq. polygrowth) has q^4 a^4. (E(q) h is a force per area, E(q) itself an energy/"
           "length^4; the check compares the terms of the bracket)"),
    C("txt-283", "derived", "exact", [("E_q", "kappa*(q**4*a**4 + pbar*q**2*a**2 + 1 - pbar)/a**4")],
      fn="tube_E", context=MEM, no_dims=True,
      note="E(q) derived from eqs. fmembrane, fsoap on the perturbed tube (symgeom.stability.tube_linear)"),
    C("txt-272", "definition", "dimensions", [("pbar", "p*a**3/kappa")], context=MEM),
    N("txt-279", "notation: for the axisymmetric flow the review's u = curl(psi z_hat) is planar (it gives "
                 "u_rho = u_z = 0 for psi(rho, z)); the derivation needs the Stokes stream function, u_rho = "
                 "(1/rho) d_z psi, u_z = -(1/rho) d_rho psi (as in symgeom.stability.stokes_tube, which reproduces "
                 "eq-146)", kind="definition"),
    C("eq-146", "quoted from literature", "exact",
      [("Lambda_dyn", "-a/2*(q*a*(I0**2 - I1**2) - 2*I0*I1)*(q*a*(K0**2 - K1**2) + 2*K0*K1)"
                      "/(I1*K1 + I0*K0 + q*a*(I1*K0 - I0*K1))")], fn="tube_dynamical_factor", context=MEM,
      no_dims=True, note="against the axisymmetric Stokes solution of symgeom.stability.stokes_tube (Stokes stream "
                         "function; the review's u = curl(psi z_hat) is planar notation, the result agrees)"),
    C("eq-147", "derived", "exact", [("lambda_g", "-kappa/(mu*a**2)*(q**4*a**4 + pbar*q**2*a**2 + 1 - pbar)"
                                                 "/(2 + (a/Lambda_dyn)*(a/l_SD))")],
      fn="tube_growth", context=MEM, no_dims=True, expect="polygrowth"),
    C("txt-284", "derived", "exact", [("p_c", "kappa/a**3")], fn="pearling_threshold", context=MEM, no_dims=True),
    C("txt-285", "derived", "numeric", [("q**4*a**4 + pbar*q**2*a**2 + 1 - pbar", "0")], compare="greater",
      corrected_compare="less", values={"a": "1e-6*meter", "q": "1e5/meter", "pbar": 2},
      context=MEM, corrected="$\\mathcal{E}<0$ (for $qa$ small)",
      corrected_forms=[("q**4*a**4 + pbar*q**2*a**2 + 1 - pbar", "0")],
      note="lambda = -kappa P/(mu a^2 (2 + ...)) is positive (unstable) where E(q) < 0: for p > kappa/a^3, "
           "E(q -> 0) = kappa (1 - pbar)/a^4 < 0 (checked at pbar = 2, qa = 0.1)"),
    C("txt-286", "derived", "exact", [("gamma", "3*kappa/(2*a**3)")], fn="substitute",
      subs=[("gamma", "p*a + kappa/(2*a**2)"), ("p", "kappa/a**3")], context=MEM,
      corrected=r"\gamma=3\kappa/(2a^2)", corrected_forms=[("gamma", "3*kappa/(2*a**2)")],
      note="with the corrected eq. gispk (gamma = p a + kappa/(2a^2)) at p = kappa/a^3; 3 kappa/(2a^3) is not a "
           "tension (dimensions)"),
    D("txt-288", note="parameter of Fig. pearling", context=MEM),
    C("txt-292", "derived", "exact", [("p_c", "-2*(1 + sqrt(2))*kappa/a**3"), ("pbar_c", "-4.828")],
      fn="buckling_threshold", quantity="p", context=MEM, no_dims=True,
      note="the double root of x^2 + pbar x + 1 - pbar at x = (qa)^2 > 0: pbar^2 + 4 pbar - 4 = 0, pbar = "
           "-2(1 + sqrt 2) = -4.828"),
    C("txt-293", "derived", "exact", [("qa", "1 + sqrt(2)")], fn="buckling_threshold", quantity="qa", context=MEM,
      no_dims=True, corrected=r"q^*a=\sqrt{1+\sqrt{2}}\approx1.554",
      corrected_forms=[("qa", "sqrt(1 + sqrt(2))")],
      note="the minimum of P(x) = x^2 + pbar x + 1 - pbar is at x* = (q* a)^2 = -pbar/2 = 1 + sqrt 2, so "
           "q* a = sqrt(1 + sqrt 2) = 1.554; 1 + sqrt 2 is (q* a)^2"),
    C("fig-07", "definition", "dimensions", [("N", "lambda_g*mu*a**2/kappa")], context=MEM,
      note="the plotted growth rate is dimensionless"),
    C("fig-08", "definition", "dimensions", [("N", "lambda_g*mu*a**2/kappa")], context=MEM),
]
