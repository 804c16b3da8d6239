"""Curves, director frames, Bishop frame and rod reconstruction (Sec. III A of the review)."""

import numpy as np
import pytest
import sympy as sp
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from symgeom.algebra import prove_zero
from symgeom.errors import FrameError, SymgeomError
from symgeom.geometry import frames as fr
from symgeom.geometry.curve import Curve, CurveError, circle, closed_root, generic_curve, helix
from symgeom.geometry.surface import cross, dot
from symgeom.jets import RootSymbol, unknown
from symgeom.verify import curve_identities as ci
from symgeom.verify.registry import Numeric, collect, run


def z(e):
    return prove_zero(e).proved


def fails(e):
    """The exact test decides the mutated identity is false (not merely unproved)."""
    return prove_zero(e).status == "failed"


R = sp.Symbol("R", positive=True)


# ---------------------------------------------------------------- closed forms
def test_circle_closed_forms():
    C = circle()
    s = C.parameter
    assert C.speed == 1
    assert z(C.curvature - 1 / R) and C.torsion == 0
    assert z(C.normal + C.position / R)  # N points to the centre of curvature
    assert z(C.binormal - sp.Matrix([0, 0, 1]))
    assert z(C.tangent - sp.Matrix([-sp.sin(s / R), sp.cos(s / R), 0]))


def test_lambdify_numeric_values():
    H = helix()
    k = H.lambdify(H.curvature, a=2.0, b=1.0)
    assert k(0.3) == pytest.approx(2.0 / 5.0)
    with pytest.raises(CurveError, match="values missing"):
        H.lambdify(H.torsion, a=2.0)


def test_helix_general_parameter():
    a, b = sp.symbols("a b", positive=True)
    H = helix()
    assert isinstance(H.speed, RootSymbol) and z(H.speed**2 - (a**2 + b**2))
    assert z(H.curvature - a / (a**2 + b**2))
    assert z(H.torsion - b / (a**2 + b**2))
    # left-handed helix: negative torsion
    Hl = helix(a, -b)
    assert z(Hl.torsion + b / (a**2 + b**2))


def test_helix_arclength_form():
    a, b, s = sp.symbols("a b s", positive=True)
    c = sp.sqrt(a**2 + b**2)
    H = Curve([a * sp.cos(s / c), a * sp.sin(s / c), b * s / c], s)
    assert H.speed == 1
    assert z(H.curvature - a / c**2) and z(H.torsion - b / c**2)
    for r in H.frenet_serret_residuals.values():
        assert z(r)


def test_generic_curve_frenet_serret_and_orthonormality():
    G = generic_curve()
    assert {str(w) for w in G.curvature.free_symbols if isinstance(w, RootSymbol)} == {"speed", "wcross"}
    for r in G.frenet_serret_residuals.values():
        assert z(r)
    assert z(G.frame_residuals)
    # the Darboux vector rotates the Frenet frame: T' = Omega x T etc.
    W = G.darboux
    for v in (G.tangent, G.normal, G.binormal):
        assert z(G.ds(v) - cross(W, v))


def test_frenet_serret_mutations_fail():
    G = generic_curve()
    T, N, B, k, t = G.tangent, G.normal, G.binormal, G.curvature, G.torsion
    assert fails(G.ds(N) - (t * B + k * T))  # wrong sign of -kappa T in eq. dN
    assert fails(G.ds(B) - t * N)  # wrong sign in eq. dB
    assert fails(G.ds(T) - 2 * k * N)
    assert fails(k - G.cross_norm / G.speed**2)  # kappa needs |r'|^3


def test_closed_root():
    a = sp.Symbol("a", positive=True)
    assert closed_root("w", 9 * a**4) == 3 * a**2
    w = closed_root("w", 1 + a**2)
    assert isinstance(w, RootSymbol) and closed_root("v", 4 + 4 * a**2, reuse=[w]) == 2 * w


def test_curve_bad_input():
    s = sp.Symbol("s")
    with pytest.raises(CurveError, match="3 components"):
        Curve([s, s**2], s)
    with pytest.raises(CurveError, match="vanishes identically"):
        Curve([1, 2, 3], s)
    with pytest.raises(CurveError, match="Symbol"):
        Curve([s, 0, 0], 2 * s)
    line = Curve([s, 2 * s, 0], s)
    assert line.is_straight and line.curvature == 0
    with pytest.raises(FrameError, match="kappa = 0"):
        line.normal
    with pytest.raises(FrameError):
        fr.frenet_frame(line)
    assert issubclass(CurveError, SymgeomError)
    with pytest.raises(AttributeError):
        line.parameter = s


# ---------------------------------------------------------------- director frames
@pytest.mark.parametrize("conv", ["ZYZ", "ZXZ"])
def test_euler_frame_strains(conv):
    F = fr.euler_frame(conv)
    assert z(F.orthonormality_residuals)
    assert z(F.strain_residuals)
    closed = fr.euler_strains(*F.angles, convention=conv)
    assert all(z(a - b) for a, b in zip(F.strains, closed))
    O1, O2, _ = F.strains
    assert z(F.curvature_squared - O1**2 - O2**2)
    # mutation: swapping two strains breaks eq. Omstrain
    phi_s = F.angles[0].shift(F.parameter)
    assert fails(F.strains[0] - closed[1])
    assert fails(F.strains[2] - (phi_s + F.angles[2].shift(F.parameter)))


def test_frenet_material_frame_relations():
    G = generic_curve()
    F = fr.frenet_frame(G)
    O1, O2, O3 = F.strains
    k, t, psi = G.curvature, G.torsion, F.psi
    assert z(F.orthonormality_residuals)
    assert z(F.strain_residuals_in_frame)
    assert z(k**2 - O1**2 - O2**2)
    assert z(O3 - F.prime(psi) - t)  # Omega_3 = psi' + tau
    assert z(dot(F.d2, G.normal) - sp.cos(psi))  # psi is the angle between N and d_2
    assert fails(O3 - F.prime(psi) + t)  # mutation: the other sign
    assert fails(O1 - k * sp.cos(psi))


def test_frame_rotation_and_omega_circle_is_a_helix():
    for subject in ("euler-zyz", "omega-circle"):
        assert all(z(r) for r in ci.frame_rotation(subject))


def test_bishop_frame_twist_free_and_mutation():
    for name in ("generic-curve", "helix"):
        assert all(z(r) for r in ci.bishop(name))
    F = fr.frenet_frame(helix(), unknown("theta", sp.Symbol("t", real=True), real=True))
    assert fails(F.strains[2])  # without theta' = -tau the frame twists


def test_director_frame_errors():
    s = sp.Symbol("s", real=True)
    with pytest.raises(FrameError, match="not orthonormal"):
        fr.DirectorFrame([1, 0, 0], [0, 1, 0], [0, 0, -1], s)  # left-handed
    with pytest.raises(FrameError, match="not orthonormal"):
        fr.DirectorFrame([sp.cos(s), sp.sin(s), 0], [0, 1, 0], [0, 0, 1], s)
    with pytest.raises(FrameError, match="3 components"):
        fr.DirectorFrame([1, 0], [0, 1, 0], [0, 0, 1], s)
    with pytest.raises(FrameError, match="Euler convention"):
        fr.euler_frame("XYZ")
    F = fr.DirectorFrame([sp.cos(s), sp.sin(s), 0], [-sp.sin(s), sp.cos(s), 0], [0, 0, 1], s)
    assert z(F.strains[2] - 1) and F.strains[0] == 0


# ---------------------------------------------------------------- reconstruction
RN = 1.3


def _axis_distance(r, n, c):
    d = r - c
    return np.linalg.norm(d - np.outer(d @ n, n), axis=1)


def test_omega_helix_reconstruction_radius_and_pitch():
    rec = fr.reconstruct([0, 1 / RN, 1 / RN], 4 * np.pi * RN)
    ex = fr.constant_strain_solution([0, 1 / RN, 1 / RN], rec.s)
    assert np.abs(rec.r - ex.r).max() < 1e-10 and np.abs(rec.d - ex.d).max() < 1e-10
    assert rec.orthonormality_error < 1e-11
    p = fr.helix_parameters(1 / RN, 1 / RN)
    assert p["radius"] == pytest.approx(RN / 2) and p["pitch"] == pytest.approx(np.pi * RN)
    # measured on the numerical centerline: axis n = (0, 1, 1)/sqrt 2, radius R/2, rise pi R per turn
    n = np.array([0, 1, 1]) / np.sqrt(2)
    e3 = np.array([0, 0, 1.0])
    pp = e3 - (e3 @ n) * n
    Lam = np.sqrt(2) / RN
    c = np.cross(n, pp) / Lam
    assert np.allclose(_axis_distance(rec.r, n, c), RN / 2, atol=1e-10)
    turn = p["arclength_per_turn"]
    rt = fr.reconstruct([0, 1 / RN, 1 / RN], turn)
    assert (rt.r[-1] - rt.r[0]) @ n == pytest.approx(np.pi * RN, abs=1e-10)
    assert np.allclose(rt.d[-1], rt.d[0], atol=1e-10)  # the frame returns after one turn


def test_omega_arc_is_a_circle():
    k0 = 0.7
    rec = fr.reconstruct([0, k0, 0], 2 * np.pi / k0)
    # Omega = kappa0 d2: circle of radius 1/kappa0 in the plane normal to d2, centre at d1/kappa0
    centre = np.array([1 / k0, 0, 0])
    assert np.allclose(np.linalg.norm(rec.r - centre, axis=1), 1 / k0, atol=1e-10)
    assert np.abs(rec.r[:, 1]).max() < 1e-12
    assert np.linalg.norm(rec.r[-1] - rec.r[0]) < 1e-10


def test_review_omega_circle_is_a_helix_not_a_circle():
    """The review's Omega_circle = (1/R)(cos(s/R) d1 + sin(s/R) d2 + d3) under d_a' = Omega x d_a."""
    s = sp.Symbol("s", real=True)
    rec = fr.reconstruct([sp.cos(s / RN) / RN, sp.sin(s / RN) / RN, 1 / RN], 4 * np.pi * RN, parameter=s)
    ex = fr.precessing_strain_solution(1 / RN, 1 / RN, 1 / RN, rec.s)
    assert np.abs(rec.r - ex.r).max() < 1e-10 and np.abs(rec.d - ex.d).max() < 1e-10
    # not closed after one (or two) circumferences 2 pi R
    i = np.argmin(np.abs(rec.s - 2 * np.pi * RN))
    assert np.linalg.norm(rec.r[i] - rec.r[0]) > 0.5 * RN
    # a helix about n = (1, 0, 2)/sqrt 5 of radius R/5: curvature 1/R, torsion 2/R
    n = np.array([1.0, 0, 2]) / np.sqrt(5)
    e3 = np.array([0, 0, 1.0])
    pp = e3 - (e3 @ n) * n
    Lam = np.sqrt(5) / RN
    assert np.allclose(_axis_distance(rec.r, n, np.cross(n, pp) / Lam), RN / 5, atol=1e-10)
    p = fr.helix_parameters(1 / RN, 2 / RN)
    assert p["radius"] == pytest.approx(RN / 5) and p["pitch"] == pytest.approx(4 * np.pi * RN / 5)
    rt = fr.reconstruct([sp.cos(s / RN) / RN, sp.sin(s / RN) / RN, 1 / RN], p["arclength_per_turn"], parameter=s)
    assert (rt.r[-1] - rt.r[0]) @ n == pytest.approx(4 * np.pi * RN / 5, abs=1e-10)
    # the curvature |d3'| = |Omega x d3| = 1/R and twist Omega_3 = 1/R, as the text says
    w = np.stack([np.cos(rec.s / RN), np.sin(rec.s / RN), np.ones_like(rec.s)], -1) / RN
    assert np.allclose(np.hypot(w[:, 0], w[:, 1]), 1 / RN)


def test_corrected_omega_circle_closes():
    s = sp.Symbol("s", real=True)
    rec = fr.reconstruct([sp.cos(s / RN) / RN, -sp.sin(s / RN) / RN, 1 / RN], 2 * np.pi * RN, parameter=s)
    assert np.linalg.norm(rec.r[-1] - rec.r[0]) < 1e-10
    centre = rec.r[:-1].mean(axis=0)  # uniform samples of one period
    assert np.allclose(centre, [0, -RN, 0], atol=1e-10)
    assert np.allclose(np.linalg.norm(rec.r - centre, axis=1), RN, atol=1e-9)
    # the tip of d_1 winds once around the rod while the centerline closes (Fig. circlehelix)
    tip = rec.tip_path(scale=0.2)
    assert tip.shape == rec.r.shape and np.allclose(tip, rec.r + 0.2 * rec.d[:, 0])
    ex = fr.precessing_strain_solution(1 / RN, -1 / RN, 1 / RN, rec.s)
    assert np.abs(rec.d - ex.d).max() < 1e-10
    # the printed Omega_circle closes under the opposite convention d_a' = d_a x Omega (all strains negated)
    neg = fr.reconstruct([-sp.cos(s / RN) / RN, -sp.sin(s / RN) / RN, -1 / RN], 2 * np.pi * RN, parameter=s)
    assert np.linalg.norm(neg.r[-1] - neg.r[0]) < 1e-10
    paths = fr.circlehelix_paths(RN, corrected=True)
    assert np.linalg.norm(paths["circle"]["r"][-1]) < 1e-10
    assert np.linalg.norm(fr.circlehelix_paths(RN)["circle"]["r"][-1]) > RN  # as printed: open


def test_dop853_agrees_and_callable_strains():
    f = lambda x: (np.cos(x) / RN, np.sin(x) / RN, 1 / RN)
    a = fr.reconstruct(f, 5.0)
    b = fr.reconstruct(f, 5.0, options=fr.ReconstructionOptions(method="dop853"))
    assert np.abs(a.r - b.r).max() < 1e-10 and np.abs(a.d - b.d).max() < 1e-10
    d0 = np.array([[0, 1.0, 0], [0, 0, 1], [1, 0, 0]])
    c = fr.reconstruct(f, 5.0, d0=d0, r0=[1, 2, 3])
    assert np.allclose(c.r, np.array([1, 2, 3]) + a.r @ d0, atol=1e-12)


def test_reconstruction_bad_input():
    with pytest.raises(FrameError, match="3 components"):
        fr.reconstruct([1, 2], 1.0)
    with pytest.raises(FrameError, match="orthonormal"):
        fr.reconstruct([0, 1, 0], 1.0, d0=2 * np.eye(3))
    with pytest.raises(FrameError, match="method"):
        fr.reconstruct([0, 1, 0], 1.0, options=fr.ReconstructionOptions(method="euler"))
    with pytest.raises(FrameError, match="undetermined|free symbols"):
        fr.reconstruct([sp.Symbol("k") * sp.Symbol("s"), 0, 0], 1.0, parameter=sp.Symbol("s"))
    with pytest.raises(FrameError):
        fr.helix_parameters(0, 0)
    rec = fr.reconstruct([0, 1, 0], 1.0)
    with pytest.raises(FrameError):
        rec.tip_path(director=4)


def test_bishop_transport_through_straight_segment():
    T, dT = ci._smooth_bend()
    tr = fr.bishop_transport(T, dT, (-1.0, 2.0), [1.0, 0.0, 0.0])
    straight = tr.s <= 0
    assert np.abs(tr.d[straight] - tr.d[0]).max() < 1e-15  # exactly constant where kappa = 0
    assert tr.tangent_error < 1e-10
    D = np.transpose(tr.d, (0, 2, 1))
    assert np.abs(np.einsum("nia,nib->nab", D, D) - np.eye(3)).max() < 1e-12
    # twist free: d_1' . d_2 = 0 (central differences of the output)
    h = tr.s[1] - tr.s[0]
    d1p = (tr.d[2:, 0] - tr.d[:-2, 0]) / (2 * h)
    assert np.linalg.norm(d1p, axis=1).max() > 0.1  # d_1 does turn (towards T) ...
    assert np.abs(np.sum(d1p * tr.d[1:-1, 1], axis=1)).max() < 1e-5  # ... but never about T (O(h^2) differences)
    with pytest.raises(FrameError, match="normal to the tangent"):
        fr.bishop_transport(T, dT, (-1.0, 2.0), [0.0, 0.0, 1.0])


# ---------------------------------------------------------------- registry
def test_curve_identities_registered_and_pass():
    names = {i.name for i in collect(("symgeom.verify.curve_identities",))}
    assert {"frenet-serret", "director-strains", "curvature-strains", "twist-torsion", "bishop-frame",
            "rod-reconstruction", "bishop-transport", "frame-rotation"} <= names
    res = run(identities=["rod-reconstruction", "bishop-transport", "frenet-serret"],
              modules=("symgeom.verify.curve_identities",))
    assert res and all(r.status in ("proved", "passed") for r in res), res
    assert {r.status for r in res if r.identity == "rod-reconstruction"} == {"passed"}
    assert isinstance(ci.reconstruction("omega-circle"), Numeric)


# ---------------------------------------------------------------- property test
coef = st.integers(min_value=-3, max_value=3)


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.lists(coef, min_size=4, max_size=4), min_size=3, max_size=3))
def test_random_polynomial_curves_satisfy_frenet_serret(cs):
    s = sp.Symbol("s", real=True)
    r = [sum(c * s**k for k, c in enumerate(row, start=1)) for row in cs]
    assume(any(sp.expand(sp.diff(e, s)) != 0 for e in r))
    C = Curve(r, s)
    assume(not C.is_straight)
    for res in C.frenet_serret_residuals.values():
        assert z(res)
    assert z(C.frame_residuals)


def test_numerical_frames_moved_to_reconstruct_and_reexported():
    from symgeom.geometry import reconstruct as rc
    for name in ("reconstruct", "bishop_transport", "constant_strain_solution", "precessing_strain_solution",
                 "circlehelix_paths", "helix_parameters", "ReconstructionOptions", "Reconstruction", "Transport"):
        assert getattr(fr, name) is getattr(rc, name) and name in fr.__all__
    s = sp.Symbol("s", real=True)
    E = fr.euler_frame("ZYZ", time=sp.Symbol("t", real=True))
    assert E.t is not None and fr.rotated_about_d3(E, s).time == E.time
    with pytest.raises(FrameError, match="time"):
        fr.DirectorFrame([1, 0, 0], [0, 1, 0], [0, 0, 1], s, time="t")
