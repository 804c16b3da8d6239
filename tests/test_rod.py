"""Rod mechanics: variations, statics, compatibility and RFT equations of motion (Sec. III)."""

from functools import lru_cache

import pytest
import sympy as sp

from symgeom.algebra import prove_zero
from symgeom.errors import EnergyError, FrameError, SymgeomError
from symgeom.geometry.surface import cross, dot
from symgeom.jets import total_diff, unknown
from symgeom.mechanics.rod import (OMEGA, S, T, DirectorFrame, RodEnergy, RodStatics, curved_rod,
                                   euler_frame, frame_from_matrix, kirchhoff, kirchhoff_force,
                                   kirchhoff_moment, reduce_trig)
from symgeom.mechanics.rod_motion import (ResistiveForceTheory, compatibility_residuals,
                                          lambda_equation_residual, relation_certificates, rft_equations,
                                          rft_residuals, unit_speed_relations, zeta_par_slender,
                                          zeta_perp_slender, zeta_rot)
from symgeom.mechanics.rod_variation import DirectorVariation, kirchhoff_balance_residuals, virtual_work


def proved(res):
    return prove_zero(reduce_trig(sp.Matrix(list(res)))).proved


def status(res):
    return prove_zero(reduce_trig(sp.Matrix(list(res)))).status


@lru_cache(maxsize=None)
def var():
    return DirectorVariation(euler_frame(S, None))


@lru_cache(maxsize=None)
def frame_st():
    return euler_frame(S, T)


@lru_cache(maxsize=None)
def kirchhoff_eq():
    return rft_equations(kirchhoff())


# ----------------------------------------------------------------------------- bad input
def test_non_orthonormal_frame_raises():
    R = 2 * sp.eye(3)
    with pytest.raises(FrameError, match="orthonormal"):
        frame_from_matrix(R)
    phi = unknown("phi", S)
    shear = sp.Matrix([[1, phi, 0], [0, 1, 0], [0, 0, 1]])
    with pytest.raises(FrameError):
        frame_from_matrix(shear)


def test_left_handed_frame_and_bad_shape_raise():
    with pytest.raises(FrameError, match="right-handed"):
        frame_from_matrix(sp.diag(1, 1, -1))
    with pytest.raises(FrameError, match="3x3"):
        DirectorFrame.from_matrix(sp.eye(2), S, None)
    assert issubclass(FrameError, SymgeomError)


def test_checked_euler_frame_is_accepted():
    fr = euler_frame(S, None, check=True)
    assert proved(fr.matrix.T * fr.matrix - sp.eye(3))


def test_one_director_frame_class():
    """The rod layer re-exports the geometry layer's frame: one class, both constructors agree."""
    from symgeom.geometry import frames
    assert DirectorFrame is frames.DirectorFrame and euler_frame is frames.euler_rod_frame
    fr = euler_frame(S, T)
    by_matrix = DirectorFrame.from_matrix(fr.matrix, S, T, check=False)
    assert by_matrix == fr and hash(by_matrix) == hash(fr) and by_matrix.t == T and fr.s == S
    assert by_matrix.strains == fr.strains and fr.matrix_s == total_diff(fr.matrix, S)
    # the two strain vectors (1/2 sum d_a x d_a' and Omega_a d_a) agree exactly
    assert proved(fr.strain_vector - fr.darboux)
    assert proved([fr.curvature_squared - fr.strains[0] ** 2 - fr.strains[1] ** 2])
    static = euler_frame(S, None)
    assert static != fr and static.t is None
    with pytest.raises(FrameError, match="static"):
        static.angular_velocity


def test_energy_with_undeclared_symbol_raises():
    A, B = sp.symbols("A B")
    with pytest.raises(EnergyError, match="undeclared"):
        RodEnergy(A / 2 * OMEGA[0] ** 2 + B * OMEGA[2], (A,))
    with pytest.raises(EnergyError):
        RodEnergy(A * OMEGA[0] ** 2, ("A",))
    with pytest.raises(EnergyError):
        RodEnergy(A * OMEGA[0] ** 2, (OMEGA[0],))
    with pytest.raises(EnergyError):
        RodEnergy(sp.Function("g")(OMEGA[0]), ())


def test_rft_rejects_anisotropic_energy():
    with pytest.raises(EnergyError, match="directors"):
        rft_equations(curved_rod())


def test_energy_moments_and_isotropy():
    A, C = sp.symbols("A C", positive=True)
    assert kirchhoff(A, C).moments == (A * OMEGA[0], A * OMEGA[1], C * OMEGA[2])
    assert kirchhoff(A, C).isotropic_bending == (A, C * OMEGA[2] ** 2 / 2)
    assert curved_rod().isotropic_bending is None


# ----------------------------------------------------------------------------- variations
def test_vecdOm_and_its_mutation():
    v = var()
    assert proved(v.vecdOm_residual)
    W = v.frame.strain_vector
    wrong = v.delta_strain_vector - v.eps_prime - sp.Matrix(cross(W, v.eps))  # Omega x eps
    assert status(wrong) == "failed"


def test_component_form_has_omega_cross_eps():
    v = var()
    assert proved(v.components_residuals)
    naive = [v.delta_strains[a] - v.component_formula("eps x Omega")[a] for a in range(3)]
    assert status(naive) == "failed"
    # (delta Omega_a) d_a is eps' exactly, not eps' + eps x Omega
    comp = v.frame.vector(v.delta_strains)
    assert status(comp - v.eps_prime - sp.Matrix(cross(v.eps, v.frame.strain_vector))) == "failed"


def test_deltachi_and_mutation():
    v = var()
    assert proved(v.deltachi_residuals)
    d, dr, c = v.frame.directors, v.delta_tangent, v.angles
    assert status([c[0] - dot(d[1], dr)]) == "failed"   # sign of eq. deltachi1 matters


def test_MdOm_and_mutation():
    v = var()
    assert proved(v.MdOm_residuals)
    fr = v.frame
    Ms = v.moment_jets()
    M = fr.vector(Ms)
    lhs = sum(Ms[a] * v.delta_strains[a] for a in range(3))
    wrong = sum(Ms[a] * fr.ds(v.angles[a]) for a in range(3)) + dot(M, cross(v.eps, fr.strain_vector))
    assert status([lhs - wrong]) == "failed"


def test_fdr3():
    v = var()
    assert proved(v.fdr3_residuals)
    F = sp.Matrix([unknown(n, S) for n in ("F1", "F2", "F3")])
    wrong = dot(F, v.delta_tangent) - dot(v.eps, cross(F, v.frame.d3))
    assert status([wrong]) == "failed"


@pytest.mark.parametrize("energy", [kirchhoff(), curved_rod()], ids=["kirchhoff", "curved"])
def test_virtual_work_gives_mombal(energy):
    vw = virtual_work(energy, var().frame)
    assert proved([vw.residual])
    # dropping d_3 x F from the Euler-Lagrange vector breaks the identity
    fr = var().frame
    el_wrong = vw.euler_lagrange + sp.Matrix(cross(fr.d3, vw.force))
    res = var().substitute_tangent(vw.integrand - fr.ds(vw.boundary_density) - dot(var().eps, el_wrong),
                                   var().displacement_jets())
    assert status([res]) == "failed"
    # the boundary terms: F(L) = F_ext(L), M(0) = -M_ext(0)
    assert set(vw.boundary_conditions) == {"L", "0"}
    assert vw.boundary_conditions["L"]["delta r"][0] == vw.force[0] - sp.Symbol("Fext_L_x")
    assert vw.boundary_conditions["0"]["eps"][0] == -vw.moment[0] - sp.Symbol("Mext_0_x")


def test_constitutive_law_is_forced():
    """A moment that is not dE/dOmega makes the virtual-work split fail."""
    A, C = sp.symbols("A C", positive=True)
    wrong_energy = RodEnergy(A / 2 * (OMEGA[0] ** 2 + OMEGA[1] ** 2) + C * OMEGA[2] ** 2, (A, C))
    good = virtual_work(kirchhoff(A, C), var().frame)
    bad = virtual_work(wrong_energy, var().frame)
    mixed = var().substitute_tangent(good.integrand - var().frame.ds(bad.boundary_density)
                                     - dot(var().eps, bad.euler_lagrange), var().displacement_jets())
    assert status([mixed]) == "failed"


def test_kirchhoff_moment_force_and_twisting_moment():
    assert proved(kirchhoff_balance_residuals(var().frame))
    fr = var().frame
    A, C = sp.symbols("A C", positive=True)
    Lam = unknown("Lambda", S)
    F_wrong = kirchhoff_force(fr, A, C, Lam) + 2 * A * fr.ds(fr.ds(fr.d3))   # +A r''' instead of -A r'''
    bal = fr.ds(kirchhoff_moment(fr, A, C)) + sp.Matrix(cross(fr.d3, F_wrong))
    assert status([dot(bal, fr.d1)]) == "failed"


def test_general_statics_balance():
    st = RodStatics(curved_rod(), var().frame)
    assert proved(st.moment_balance_residual)


# ----------------------------------------------------------------------------- closed forms
def test_straight_twisted_rod():
    theta = unknown("theta", S, T)
    c, n = sp.cos(theta), sp.sin(theta)
    fr = DirectorFrame.from_matrix(sp.Matrix([[c, -n, 0], [n, c, 0], [0, 0, 1]]), S, T)
    assert [sp.simplify(w) for w in fr.strains] == [0, 0, theta.shift(S)]
    assert sp.simplify(fr.angular_velocity_components[2] - theta.shift(T)) == 0
    A, C = sp.symbols("A C", positive=True)
    st = RodStatics(kirchhoff(A, C), fr)
    assert sp.simplify(st.twisting_moment - C * theta.shift(S).shift(S)) == 0
    # RFT: twist diffuses, zeta_r d_t Omega_3 = C Omega_3'' on a straight rod; the tension is linear
    eq = kirchhoff_eq()
    straight = {j: 0 for j in eq.inputs[:15]}
    straight[eq.r[1][2]] = 1
    tw = eq.twist_rate.xreplace(straight)
    assert sp.simplify(tw - C * eq.Omega3.shift(S, 2) / eq.rft.zeta_r) == 0
    assert eq.tension_ode.a0.xreplace(straight) == 0 and eq.tension_ode.rhs.xreplace(straight) == 0


def _helix_jets(eq, R, h):
    c = sp.sqrt(R**2 + h**2)
    r = sp.Matrix([R * sp.cos(S / c), R * sp.sin(S / c), h * S / c])
    reps = {}
    for k in range(1, 6):
        dk = r.diff(S, k)
        for i in range(3):
            reps[eq.r[k][i]] = dk[i]
    return reps, R / c**2, h / c**2


def test_helix_equilibrium():
    """A helix with constant twist is an equilibrium when Lambda = C Omega_3 tau - A (kappa^2 + tau^2)."""
    eq = kirchhoff_eq()
    R, h, w3 = sp.symbols("R h w3", positive=True)
    A, C = eq.energy.moduli
    reps, kap, tau = _helix_jets(eq, R, h)
    Lam = C * w3 * tau - A * (kap**2 + tau**2)
    reps.update({eq.Omega3: w3, eq.Omega3.shift(S): 0, eq.Omega3.shift(S, 2): 0,
                 eq.Lambda: Lam, eq.Lambda.shift(S): 0, eq.Lambda.shift(S, 2): 0})
    assert prove_zero(eq.velocity.xreplace(reps)).proved
    assert prove_zero(eq.twist_rate.xreplace(reps)).proved
    ode = eq.tension_ode
    assert prove_zero(ode.lhs(eq.Lambda).xreplace(reps) - ode.rhs.xreplace(reps)).proved
    # another tension does not give equilibrium
    reps[eq.Lambda] = Lam + 1
    assert prove_zero(eq.velocity.xreplace(reps)).status == "failed"


# ----------------------------------------------------------------------------- compatibility
def test_compatibility_relations():
    res = compatibility_residuals(frame_st())
    for key in ("ddt", "dOmisomprime", "dOmisomprime-components", "fortwist", "compatibility"):
        assert proved(res[key]), key
    fr = frame_st()
    O, o = fr.strains, fr.angular_velocity_components
    wrong = fr.dt(O[2]) - fr.ds(o[2]) - O[1] * o[0] + O[0] * o[1]   # omega x Omega components
    assert status([wrong]) == "failed"


# ----------------------------------------------------------------------------- RFT
def test_rft_drag_and_mobility_are_inverse():
    z = ResistiveForceTheory()
    f = sp.Matrix(sp.symbols("f1:4"))
    d3 = sp.Matrix([sp.Rational(3, 5), 0, sp.Rational(4, 5)])
    assert sp.simplify(z.drag(z.velocity(f, d3), d3) + f) == sp.zeros(3, 1)
    om = sp.Matrix(sp.symbols("o1:4"))
    assert sp.simplify(z.torque(om, d3) + z.zeta_r * om.dot(d3) * d3) == sp.zeros(3, 1)


def test_slender_body_coefficients():
    eta, a, lam = 1e-3, 1e-8, 1e-5
    zp, zl = zeta_perp_slender(eta, a, lam), zeta_par_slender(eta, a, lam)
    assert abs(zp / zl - 2) < 1e-12
    assert abs(zp - 4 * 3.141592653589793e-3 / 6.907755278982137) < 1e-12
    assert abs(zeta_rot(eta, a) - 4 * 3.141592653589793 * 1e-19) < 1e-30
    e, r, L = sp.symbols("eta a lambda", positive=True)
    assert zeta_perp_slender(e, r, L) == 4 * sp.pi * e / sp.log(L / r)


def test_lambda_equation():
    assert prove_zero(lambda_equation_residual()).proved
    # isotropic mobility (forgetting zeta_par != zeta_perp) does not give eq. LambdaEqn
    from symgeom.mechanics.rod_motion import stereographic_tangent

    z = ResistiveForceTheory()
    t1 = stereographic_tangent(S)
    f = sp.Matrix([unknown(n, S) for n in ("f1", "f2", "f3")])
    v = f / z.zeta_perp
    wrong = z.zeta_par * dot(t1, total_diff(v, S)) - (dot(total_diff(f, S), t1)
                                                      + (1 - z.ratio) * dot(f, total_diff(t1, S)))
    assert prove_zero(wrong).status == "failed"


def test_unit_speed_relations():
    rel = unit_speed_relations(5)
    assert len(rel) == 5
    eq = kirchhoff_eq()
    assert all(prove_zero(r).proved for r in relation_certificates(rel, eq.algebra, eq.r))
    bad = dict(rel)
    k = list(bad)[3]
    bad[k] = bad[k] + 1
    assert not all(prove_zero(r).proved for r in relation_certificates(bad, eq.algebra, eq.r))


def test_rft_equations_chain_and_inputs():
    eq = kirchhoff_eq()
    assert eq.free_symbols_ok()
    assert eq.tension_ode.a2 == 1 and eq.tension_ode.a1 == 0
    A, C = eq.energy.moduli
    G22 = dot(eq.r[2], eq.r[2])
    assert sp.expand(eq.tension_ode.a0 + eq.rft.ratio * G22) == 0
    assert sp.simplify(eq.spin_rate - C * eq.Omega3.shift(S) / eq.rft.zeta_r) == 0
    res = rft_residuals(eq)
    for key in ("force", "algebra", "relations", "reduction", "reqn"):
        assert all(prove_zero(r).proved for r in res[key]), key


def test_rft_mutated_tension_fails():
    eq = kirchhoff_eq()
    res = rft_residuals(eq)
    A, C = eq.energy.moduli
    t1 = eq.r[1]
    F = -A * eq.r[3] + C * eq.Omega3 * sp.Matrix(cross(t1, eq.r[2])) + eq.Lambda * t1
    f = total_diff(F, S)
    T_wrong = dot(total_diff(f, S), t1) + (1 + eq.rft.ratio) * dot(f, eq.r[2])   # wrong sign of rho
    alg = eq.algebra
    assert prove_zero(T_wrong - alg.components(eq.invariant["unreduced"]["tension"], eq.r)).status == "failed"
    assert res


def test_rft_other_twist_energy():
    A, C = sp.symbols("A C", positive=True)
    w1, w2, w3 = OMEGA
    E = RodEnergy(A / 2 * (w1**2 + w2**2) + C / 4 * w3**4, (A, C), "quartic-twist")
    eq = rft_equations(E)
    assert eq.free_symbols_ok()
    assert sp.simplify(eq.spin_rate - 3 * C * eq.Omega3**2 * eq.Omega3.shift(S) / eq.rft.zeta_r) == 0
    res = rft_residuals(eq)
    assert all(prove_zero(r).proved for k in ("algebra", "reduction") for r in res[k])


@pytest.mark.slow
def test_rft_full_unit_speed_check():
    """The tension ODE equals f'.r' + (1 - rho) f.r'' directly on a generic unit-speed curve (no chain)."""
    res = rft_residuals(kirchhoff_eq(), full=True)
    assert prove_zero(res["unit-speed"][0]).proved


def test_registered_rod_identities_subset():
    from symgeom.verify.registry import collect, run

    names = {i.name for i in collect()}
    for n in ("rod-vecdOm", "rod-dO-components", "rod-deltachi", "rod-MdOm", "rod-fdr3",
              "rod-mombal-kirchhoff", "rod-compatibility", "rod-fortwist", "rft-tension-equation",
              "planar-line-tension"):
        assert n in names
    results = run(identities=["rod-fdr3", "rod-deltachi", "planar-line-tension"])
    assert results and all(r.status == "proved" for r in results)


@pytest.mark.slow
def test_all_rod_identities_prove():
    from symgeom.verify.rod_identities import IDENTITIES
    from symgeom.verify.registry import run

    results = run(identities=[i.name for i in IDENTITIES])
    assert len(results) == 18
    assert all(r.status == "proved" for r in results), [(r.identity, r.status, r.detail) for r in results]


def test_cli_report():
    from symgeom.mechanics.rod_cli import derivation_report

    rep = dict(derivation_report("kirchhoff"))
    assert "tension equation (eq. LambdaEqn made explicit; |r'| = 1)" in rep
    rep2 = dict(derivation_report("curved"))
    assert any("twisting moment" in k for k in rep2)


# ----------------------------------------------------------------------------- body-frame form
def test_body_frame_equations_any_energy():
    from symgeom.mechanics.rod_motion import rft_body_equations

    eq = rft_body_equations(curved_rod())
    assert eq.free_symbols_ok()
    assert eq.tension_ode.a2 == 1 and eq.tension_ode.a1 == 0
    w1, w2, w3 = eq.strains
    assert sp.expand(eq.tension_ode.a0 + eq.rft.ratio * (w1**2 + w2**2)) == 0
    A1, A2, C, k1, tau0 = curved_rod().moduli
    # anisotropic bending couples to the spin: zeta_r omega_3 = M_3' + Omega_1 M_2 - Omega_2 M_1
    m = C * w3.shift(S) + w1 * A2 * w2 - w2 * A1 * (w1 - k1)
    assert sp.expand(eq.angular_velocity[2] * eq.rft.zeta_r - m) == 0
    assert all(eq.tension.shift(S, 2) not in r.free_symbols for r in eq.strain_rates)


def test_body_and_centerline_forms_agree():
    from symgeom.mechanics.rod_motion import body_centerline_residuals, body_derivative_residuals

    assert all(prove_zero(r).proved for r in body_centerline_residuals())
    assert proved(body_derivative_residuals(var().frame))


def test_body_centerline_mutation_wrong_tension_shift():
    """Identifying Lambda_F with the review's Lambda (no A kappa^2 shift) breaks the agreement."""
    from symgeom.mechanics import rod_motion as rm

    body = rm.rft_body_equations(kirchhoff())
    cen = kirchhoff_eq()
    Om = body.strains
    reps, cur = {}, (sp.S.Zero, sp.S.Zero, sp.S.One)
    for k in range(1, 6):
        for c in range(3):
            reps[cen.r[k][c]] = cur[c]
        x = rm._cross_c(Om, cur)
        cur = tuple(sp.expand(total_diff(cur[a], S) + x[a]) for a in range(3))
    breps = {body.tension: cen.Lambda, body.tension.shift(S): cen.Lambda.shift(S)}
    diff = sp.expand(cen.force[2].xreplace(reps) - body.force[2].xreplace(breps))
    assert prove_zero(diff).status == "failed"


def test_doctests_of_rod_modules():
    import doctest
    import importlib

    for name in ("rod", "rod_variation", "rod_motion", "planar", "scales", "rod_cli"):
        mod = importlib.import_module(f"symgeom.mechanics.{name}")
        res = doctest.testmod(mod)
        assert res.failed == 0 and res.attempted > 0, name
