"""Curation of Sec. III (filaments).

Vector equations are transcribed with placeholders (``T, N, B, d1, d2, d3, Omega``) and the
functions ``cross``, ``dot``, ``D`` (d/ds); see :mod:`symgeom.audit.rod_checks`.  The variational
identities of Sec. III B-C belong to the rod layer and are checked by its registered identities
(``symgeom verify --identity rod-...``).
"""

from __future__ import annotations

from .factories import curated, definition, not_checkable, quoted, registered_identity

ROD = "rod"
E_ROD = "A/2*(Omega_1**2 + Omega_2**2) + C/2*Omega_3**2"

CURATED = [
    # ---------------------------------------------------------------- III A kinematics
    definition("eq-019", note="first fundamental form of the centerline", context=ROD, expect="ds1d"),
    definition("eq-020", note="definition of the strains Omega (Darboux vector of the director frame); that such an "
                              "Omega exists and has the components of txt-055 is checked there", context=ROD,
               expect="Omstrain"),
    curated("eq-021.1", "identity", "exact", [("D(N)", "tau*B - kappa*T")], fn="frenet", context=ROD, expect="dN"),
    curated("eq-021.2", "identity", "exact", [("D(B)", "-tau*N")], fn="frenet", context=ROD, expect="dB"),
    curated("eq-021.3", "identity", "exact", [("D(T)", "kappa*N")], fn="frenet", context=ROD, expect="dT"),
    curated("txt-053", "definition", "exact", [("Omega", "Omega_1*d1 + Omega_2*d2 + Omega_3*d3")], fn="director_frame",
            context=ROD, note="Omega from d_a' = Omega x d_a (symgeom.geometry.frames) on the generic Euler frame",
            expect="\\bOm=\\Omega_1"),
    curated("txt-055", "identity", "exact", [("Omega_1", "dot(D(d2), d3)")], fn="director_frame", context=ROD,
            note="Omega_1 = d_2'.d_3 follows from eq. Omstrain: (Omega x d_2).d_3 = Omega.d_1",
            expect="\\Omega_1=\\hat"),
    curated("txt-058", "identity", "exact", [("kappa**2", "Omega_1**2 + Omega_2**2")], fn="material_frame", context=ROD,
            note="on the generic curve with the material frame d_2 = cos psi N + sin psi B (Fig. FSandMaterial)",
            expect="\\kappa^2=\\Omega_1^2"),
    curated("txt-059", "identity", "exact", [("Omega_3", "D(psi) + tau")], fn="material_frame", context=ROD,
            note="with d_2 = cos psi N + sin psi B; the opposite orientation d_2 = cos psi N - sin psi B (also "
                 "d_2.N = cos psi) gives -psi' + tau", expect="\\psi'+\\tau"),
    curated("txt-082", "identity", "exact", [("kappa**2", "Omega_1**2 + Omega_2**2")], fn="material_frame", context=ROD,
            reading="kappa = sqrt(Omega_1^2 + Omega_2^2) checked squared (kappa >= 0)",
            no_dims=True, note="checked squared, as txt-058 (kappa >= 0; the generic curve's kappa is a closed root)"),
    definition("txt-060", note="definition of psi", context=ROD, expect="\\cos\\psi"),
    curated("txt-063", "numerical claim", "exact", [("Omega", "kappa_0*d2")], fn="rod_shape",
            mutations=("scale", "drop"), shapes=("circle",),
            kappa="kappa_0", context=ROD, no_dims=True, expect="\\kappa_0\\bd_2$"),
    curated("txt-064", "numerical claim", "exact", [("Omega", "kappa_0*d2 + tau_0*d3")], fn="rod_shape",
            mutations=("scale", "drop"), shapes=("helix",),
            kappa="kappa_0", twist="tau_0", context=ROD, no_dims=True, expect="\\tau_0\\bd_3"),
    curated("clm-01", "numerical claim", "exact", [("Omega", "kappa_0*d2"), ("Omega", "kappa_0*d2 + tau_0*d3")],
            fn="rod_shape", mutations=("drop",),
            note="the claims hold for any kappa_0, tau_0 (so scaling a term is no mutation of them); dropping "
                 "kappa_0 d2 leaves a straight twisted rod, not a helix", shapes=("circle", "helix"), context=ROD,
            no_dims=True),
    curated("eq-022", "numerical claim", "exact", [("Omega", "cos(s/R)/R*d1 + sin(s/R)/R*d2 + d3/R")], fn="rod_shape",
            mutations=("scale", "drop"), shapes=("circle",), kappa="1/R", twist="1/R", context=ROD, no_dims=True,
            corrected=r"\bOm_{\mathrm{circle}}=\frac{1}{R}\cos(s/R)\bd_1-\frac{1}{R}\sin(s/R)\bd_2+\frac{1}{R}\bd_3",
            corrected_forms=[("Omega", "cos(s/R)/R*d1 - sin(s/R)/R*d2 + d3/R")],
            note="with d_a' = Omega x d_a (eq. Omstrain) the printed strains give a closed-up but NON-planar curve: "
                 "the curvature vector (Omega_1, Omega_2) turns at +1/R in the body frame while the frame twists at "
                 "+1/R, so it turns at 2/R relative to a twist-free frame (torsion != 0). A circle needs the "
                 "curvature vector to counter-rotate, Omega_2 = -sin(s/R)/R (or Omega_3 = -1/R). Check: reconstruct "
                 "the rod (R = 1.3) and test closed + planar + radius R", expect="\\bOm_{\\mathrm{circle}}"),
    curated("clm-02", "numerical claim", "exact", [("Omega", "cos(s/R)/R*d1 + sin(s/R)/R*d2 + d3/R")], fn="rod_shape",
            mutations=("scale", "drop"), shapes=("circle",), kappa="1/R", twist="1/R", context=ROD, no_dims=True,
            corrected="(with $\\Omega_2=-\\sin(s/R)/R$) describes a rod bent into a circle with curvature $1/R$ and "
                      "twist $1/R$",
            corrected_forms=[("Omega", "cos(s/R)/R*d1 - sin(s/R)/R*d2 + d3/R")], note="see eq-022"),
    curated("eq-023", "numerical claim", "exact", [("Omega", "d2/R + d3/R")], fn="rod_shape",
            mutations=("scale", "drop"), shapes=("helix",),
            kappa="1/R", twist="1/R", context=ROD, no_dims=True, expect="\\bOm_{\\mathrm{helix}}"),
    curated("clm-03", "numerical claim", "exact", [("Omega", "d2/R + d3/R")], fn="rod_shape",
            mutations=("scale", "drop"), shapes=("helix",), kappa="1/R", twist="1/R", context=ROD, no_dims=True),
    not_checkable("fig-02", "verbal caption (the rods of eqs. eq-022, eq-023)", kind="definition"),
    not_checkable("fig-03", "verbal caption (delta chi_1 != 0 illustrates eq. dchi1)", kind="definition"),
    # ---------------------------------------------------------------- III B energies, forces
    definition("txt-065", [("E", "gamma*s")], context=ROD, note="line tension gamma (energy per length)"),
    definition("eq-024", [("E", "f*ell*s"), ("E", "p*A_enc")], context=ROD,
               note="virtual work with the area constraint; p is the Lagrange multiplier of -p delta A", expect="dE2d"),
    definition("eq-025.1", note="definition of the variation of the length element", context=ROD),
    curated("eq-025.2", "derived", "exact", [("delta_ds", "dot(rp, drp)")], fn="first_variation_ds", context=ROD,
            no_dims=True, expect="deltads"),
    curated("eq-026.1", "derived", "exact", [("integrand", "f - p*N")], fn="droplet_force", integrand=True,
            by_parts=True, context=ROD, no_dims=True,
            corrected=r"\delta E_\mathrm{tot}=\gamma\int\br'\cdot(\delta\br)'\dd s"
                      r"+\int\left(\beff+p\hat\mathbf{N}\right)\cdot\delta\br\dd s",
            corrected_forms=[("integrand", "f + p*N")],
            note="with N the Frenet normal (pointing to the centre of curvature, kappa >= 0) and A the enclosed area, "
                 "delta A = -int N.delta r ds, so -p delta A contributes +p N. Check: Euler-Lagrange derivative of "
                 "gamma |r'| - p (x y' - y x')/2 on a generic closed ccw curve"),
    curated("eq-026.2", "derived", "exact", [("integrand", "-gamma*rss + f - p*N")], fn="droplet_force", integrand=True,
            context=ROD, no_dims=True,
            corrected=r"\int\left(-\gamma\br''+\beff+p\hat\mathbf{N}\right)\cdot\delta\br\dd s",
            corrected_forms=[("integrand", "-gamma*rss + f + p*N")], note="see eq-026.1"),
    curated("eq-027", "derived", "exact", [("f", "gamma*kappaN + p*N")], fn="droplet_force", context=ROD, no_dims=True,
            corrected=r"\beff=(\gamma \kappa - p)\hat\mathbf{N}", corrected_forms=[("f", "gamma*kappaN - p*N")],
            note="sign of p (see eq-026.1): f = (gamma kappa - p) N; equilibrium f = 0 then gives p = gamma kappa, so "
                 "the Lagrange multiplier p is the pressure INSIDE minus outside (the text says outside minus inside, "
                 "which is consistent only with the printed sign)", expect="(\\gamma \\kappa + p)"),
    definition("eq-028", note="general rod energy", context=ROD, expect="genE"),
    curated("eq-029", "definition", "exact", [(E_ROD, "A/2*kappa**2 + C/2*Omega_3**2")], fn="material_frame",
            context=ROD, no_dims=True, note="the second form uses kappa^2 = Omega_1^2 + Omega_2^2 (txt-058)",
            expect="st_rodE"),
    definition("eq-030", note="inextensibility constraint on the variation", context=ROD, expect="dsiszero"),
    definition("eq-031", note="consequence of eq. dsiszero", context=ROD, expect="deltads_commute"),
    curated("eq-032.1", "identity", "exact", [("Omega_1", "dot(D(d2), d3)")], fn="director_frame", context=ROD,
            note="same algebra as txt-055 with the variation delta in place of d/ds (delta d_a = eps x d_a)",
            expect="dchi1"),
    registered_identity("eq-033.1", "rod-deltachi", context=ROD, expect="deltachi1"),
    registered_identity("eq-033.2", "rod-deltachi", context=ROD, expect="deltachi2"),
    registered_identity("eq-034", "rod-vecdOm", context=ROD, expect="vecdOm"),
    registered_identity("eq-035.1", "rod-dO-components", context=ROD, expect="dO1"),
    registered_identity("eq-035.2", "rod-dO-components", context=ROD, expect="dO2"),
    registered_identity("eq-035.3", "rod-dO-components", context=ROD, expect="dO3"),
    definition("eq-036.1", note="virtual work of the rod (with eq-036.2, eq-036.3)", context=ROD),
    definition("eq-036.2", note="end forces", context=ROD),
    definition("eq-036.3", note="end moments", context=ROD, expect="dEtotrod"),
    definition("eq-037", note="chain rule with M_a = dE/dOmega_a", context=ROD),
    registered_identity("eq-038.1", "rod-MdOm", context=ROD, expect="MdOm1"),
    registered_identity("eq-038.2", "rod-MdOm", context=ROD, expect="MdOm2"),
    registered_identity("eq-038.3", "rod-MdOm", context=ROD, expect="MdOm3"),
    registered_identity("eq-039.1", "rod-fdr3", context=ROD),
    registered_identity("eq-039.2", "rod-fdr3", context=ROD),
    registered_identity("eq-039.3", "rod-fdr3", context=ROD, expect="fdr3"),
    registered_identity("eq-040", "rod-mombal-kirchhoff", context=ROD, expect="mombal"),
    curated("txt-094", "derived", "exact", [("M", "A*(Omega_1*d1 + Omega_2*d2) + C*Omega_3*d3")], fn="director_frame",
            energy=E_ROD, context=ROD, no_dims=True, note="M = (dE/dOmega_a) d_a for the energy density st_rodE"),
    curated("eq-041", "derived", "exact", [("M", "A*cross(d3, D(d3)) + C*Omega_3*d3")], fn="director_frame",
            energy=E_ROD, context=ROD, no_dims=True, note="M = (dE/dOmega_a) d_a on the generic Euler frame",
            expect="Melas"),
    registered_identity("eq-042", "rod-mombal-kirchhoff", context=ROD, expect="\\Lambda\\br'"),
    registered_identity("txt-098", "rod-mombal-kirchhoff", context=ROD, kind="derived"),
    registered_identity("txt-114", "rft-lambda-equation", context=ROD, kind="derived"),
    # ---------------------------------------------------------------- III C compatibility
    definition("eq-043", note="definition of the angular velocity", context=ROD, expect="ddt"),
    registered_identity("txt-106", "rod-compatibility", context=ROD, kind="identity",
                        note="the compatibility relations follow from the equality of mixed derivatives"),
    registered_identity("eq-044", "rod-compatibility", context=ROD, expect="dOmisomprime"),
    registered_identity("eq-045", "rod-fortwist", context=ROD, expect="fortwist"),
    registered_identity("eq-046", "rod-compatibility", context=ROD, expect="compatibility}"),
    # ---------------------------------------------------------------- III D viscous forces
    definition("txt-107", [("sigma_zz", "-p + eta*v/ell")], note="Newtonian stress", context="membrane"),
    definition("eq-047.1", [("eta*v/ell**2", "p/ell")], note="Stokes equations (standard)", context="membrane",
               kind="quoted from literature", expect="stokes1"),
    definition("eq-047.2", note="incompressibility", context="membrane", expect="stokes2"),
    definition("eq-048", [("f_v", "zeta_perp*v"), ("f_v", "zeta_par*v")], context=ROD,
               note="resistive force theory (Gray & Hancock; Lighthill)", kind="quoted from literature", expect="sbhf"),
    curated("eq-049.1", "quoted from literature", "dimensions", [("zeta_perp", "4*pi*mu/log(lam/a)")], context=ROD,
            corrected=r"\zeta_\perp\sim4\pi\eta/\ln(\lambda/a)", corrected_forms=[("zeta_perp", "4*pi*eta/log(lam/a)")],
            note="mu is the review's SURFACE viscosity (force time/length, Sec. II C); the friction coefficients of a "
                 "filament are a 3D viscosity eta over a logarithm (the rest of the review uses eta: zeta_r = 4 pi eta "
                 "a^2). Also a is called the filament diameter here but its radius elsewhere (immaterial at log "
                 "accuracy)", expect="zperpasymp"),
    curated("eq-049.2", "quoted from literature", "dimensions", [("zeta_par", "2*pi*mu/log(lam/a)")], context=ROD,
            corrected=r"\zeta_{||}\sim2\pi\eta/\ln(\lambda/a)", corrected_forms=[("zeta_par", "2*pi*eta/log(lam/a)")],
            note="see eq-049.1", expect="zparasymp"),
    definition("eq-050", [("m_v", "zeta_r*omega")], context=ROD, note="rotational drag", expect="sbhm"),
    curated("txt-109", "quoted from literature", "exact", [("zeta_r", "4*pi*eta*a**2")], fn="rotating_cylinder",
            context=ROD, note="from the Stokes flow u_theta = omega a^2/r around a rotating cylinder",
            expect="4\\pi\\eta a^2"),
    # ---------------------------------------------------------------- III E equations of motion
    definition("eq-051", note="force balance", context=ROD),
    curated("eq-052", "derived", "dimensions", [("zeta_perp*v", "A*ell/ell**4"), ("zeta_perp*v", "C*Omega/ell**2"),
                                                ("zeta_perp*v", "Lambda/ell")], context=ROD,
            note="dimensions of each term (the exact form is F' of eq. F with eq. sbhf)", expect="reqn"),
    curated("eq-053", "derived", "exact", [("v", "f_par/zeta_par + f_perp/zeta_perp")], fn="rft_inverse", context=ROD,
            no_dims=True),
    registered_identity("eq-054", "rft-tension-equation", context=ROD, expect="LambdaEqn"),
    definition("eq-055", note="moment balance", context=ROD, expect="momentbalance"),
    curated("eq-056", "derived", "dimensions", [("C*Omega_3/ell", "zeta_r*omega")], context=ROD,
            note="dimensions; the tangential projection itself is part of the rod layer (rod-mombal-kirchhoff)",
            expect="tanmbal"),
    curated("eq-057", "derived", "exact", [("zeta_r*Omega3_t", "C*Omega3_ss + zeta_r*W")], fn="substitute",
            reading="the derivatives as jets (Omega3_t, Omega3_ss) and W for the triple product r' x r'' . (d_t r)'",
            subs=[("Omega3_t", "omega3_s + W"), ("omega3_s", "C*Omega3_ss/zeta_r")], context=ROD, no_dims=True,
            note="combines eq. compatibility (Omega3_t = omega3_s + W, W = r' x r''.(d_t r)') with the derivative of "
                 "eq. tanmbal", expect="twisteqn"),
    curated("txt-116", "scaling estimate", "scaling", [("tau_b", "zeta_perp*L**4/A")],
            balance=("zeta_perp*h/tau_b", "A*h/L**4"), context=ROD, expect="\\zeta_\\perp L^4/A"),
    curated("txt-117", "scaling estimate", "scaling", [("tau_t", "zeta_r*L**2/C")],
            balance=("zeta_r*Omega/tau_t", "C*Omega/L**2"), context=ROD,
            note="a scaling estimate from eq. twisteqn (printed with '=')", expect="\\zeta_\\mathrm{r}L^2/C"),
    # ---------------------------------------------------------------- III F twirling
    not_checkable("fig-04", "verbal caption", kind="definition"),
    definition("txt-119", [("C*Omega/ell", "zeta_r*omega")], context=ROD, note="eq. tanmbal without the index 3"),
    curated("eq-058", "derived", "exact", [("Omega", "zeta_r*omega_0*(s - L)/C")], fn="twist_profile", context=ROD,
            expect="ExTwistProfile"),
    curated("txt-124", "scaling estimate", "dimensions", [("C*Omega_crit", "A/L")], context=ROD),
    quoted("txt-125", note="C ~ A for ordinary materials (Landau & Lifshitz)", context=ROD),
    curated("txt-126", "scaling estimate", "dimensions", [("zeta_r*omega_crit*L", "A/L")], context=ROD),
    curated("eq-059", "scaling estimate", "scaling", [("omega_crit", "A/(zeta_r*L**2)")],
            balance=("zeta_r*omega_crit*L", "A/L"), context=ROD, expect="ExOmegaCritEst"),
    curated("eq-060", "derived", "dimensions", [("zeta_perp*v", "A*ell/ell**4"), ("zeta_perp*v", "C*Omega*ell/ell**3")],
            context=ROD, note="dimensions of each term (linearisation of eq. reqn)", expect="ExLinrEqn"),
    curated("eq-061", "derived", "exact",
            [("zeta_perp*xi_t", "-A*xi_ssss + I*zeta_r*omega_0*((s - L)*xi_sss + xi_ss)")],
            fn="complex_linearised", context=ROD, no_dims=True,
            note="[(s-L) xi'']' written out; z x (x, y) = (-y, x) becomes i xi", expect="ExComplexEqn"),
    curated("eq-062", "quoted from literature", "reproduce", [("omega_crit", "8.9*A/(zeta_r*L**2)")],
            row="twirling.omega_c", decimals=1, context=ROD,
            note="numerical onset of the twirling instability (symgeom.problems.twirling.linear), Wolgemuth et al. (2000)",
            expect="8.9"),
    curated("eq-063", "quoted from literature", "reproduce", [("chi", "22.9*A/(zeta_perp*L**4)")],
            row="twirling.chi", decimals=1, context=ROD,
            corrected=r"\chi\approx22.8\frac{A}{\zeta_\perp L^4}", corrected_forms=[("chi", "22.8*A/(zeta_perp*L**4)")],
            note="the converged eigenvalue (symgeom.problems.twirling.linear, clamped/free) gives chi zeta_perp L^4/A = "
                 "22.8456, which rounds to 22.8 (the review, quoting Wolgemuth 2009 private communication, prints "
                 "22.9)",
            expect="22.9"),
    curated("clm-04", "scaling estimate", "dimensions", [("zeta_perp/zeta_r", "L**2/a**2")], context=ROD,
            corrected="the ratio $\\zeta_\\perp L^2/\\zeta_\\mathrm{r}$ is of order $L^2/a^2$ "
                      "($\\zeta_\\perp/\\zeta_\\mathrm{r}\\sim 1/a^2$ up to a logarithm)",
            corrected_forms=[("zeta_perp*L**2/zeta_r", "L**2/a**2")],
            note="zeta_perp/zeta_r ~ 1/(a^2 ln) is an inverse area, not the pure number L^2/a^2; omega_crit/chi = "
                 "(8.9/22.9) zeta_perp L^2/zeta_r is the ratio of order L^2/a^2"),
]
