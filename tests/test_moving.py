"""Strain rate and continuity of a moving surface (Sec. IV C of the review)."""

import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from symgeom.algebra import prove_zero
from symgeom.errors import SymgeomError
from symgeom.geometry import Surface, charts
from symgeom.geometry.moving import SurfaceVelocity, VelocityError, generic_velocity, rigid_velocity
from symgeom.verify import moving_identities as mi
from symgeom.verify.registry import run


def z(e):
    return prove_zero(e).proved


def fails(e):
    """The exact test decides the mutated identity is false (not merely unproved)."""
    return prove_zero(e).status == "failed"


@pytest.mark.parametrize("chart", mi.CHARTS)
def test_moving_identities_on_chart(chart):
    for check in (mi.strain_rate, mi.rigid_motion, mi.continuity, mi.incompressibility):
        res = check(chart)
        assert res and all(z(r) for r in res), (check.__name__, chart)


@pytest.mark.parametrize("chart", ["monge", "sphere", "generic"])
def test_mutations_fail(chart):
    S = mi._chart(chart)
    V = mi._velocity(chart)
    K, H = S.second_form, S.mean_curvature
    DV = V.covariant.covariant_derivative()
    wrong = sp.Matrix(2, 2, lambda a, b: (DV[a, b] + DV[b, a] + 2 * K[a, b] * V.normal) / 2)  # +2K V_n
    assert fails(V.strain_rate_extrinsic - wrong)
    assert fails(V.gdg - 2 * (V.divergence + 2 * H * V.normal))  # wrong sign of 2H V_n
    assert fails(V.gdg - (V.divergence - 2 * H * V.normal))  # missing factor 2 in eq. GdG


def test_inflating_sphere_strains_without_velocity_gradients():
    S = charts.sphere()
    R = sp.Symbol("R", positive=True)
    V = SurfaceVelocity(S, (0, 0), 1)  # uniform inflation V = n
    assert z(V.strain_rate - S.metric / R)  # S_ab = -K_ab V_n = g_ab / R
    assert z(V.strain_rate_trace - 2 / R)  # = -2 H V_n with H = -1/R
    assert z(V.area_rate - 2 / R)
    assert z(V.strain_rate_extrinsic - V.strain_rate)


def test_normal_velocity_gradients_do_not_strain():
    V = generic_velocity(charts.monge())
    jets = {j for e in V.strain_rate for j in e.free_symbols if getattr(j, "function", None) == "Vn"}
    assert {j.order for j in jets} == {0}


def test_non_rigid_field_strains():
    P = charts.plane()
    x, y = P.coords
    V = SurfaceVelocity.from_vector(P, [x, 0, 0])  # uniform extension along x
    assert z(V.strain_rate_extrinsic - sp.Matrix([[1, 0], [0, 0]]))
    assert z(V.strain_rate_trace - 1)
    W = rigid_velocity(charts.torus(), omega=(0, 0, 0))  # pure boost
    assert z(W.strain_rate_extrinsic)
    # a rotation plus a strain is detected
    C = charts.cylinder()
    phi, zc = C.coords
    U = SurfaceVelocity.from_vector(C, list(rigid_velocity(C).vector + sp.Matrix([0, 0, zc])))
    assert fails(U.strain_rate_extrinsic)


def test_from_vector_roundtrip():
    S = charts.sphere()
    V = generic_velocity(S)
    W = SurfaceVelocity.from_vector(S, V.vector)
    assert z(sp.Matrix(W.tangential) - sp.Matrix(V.tangential)) and z(W.normal - V.normal)


def test_bad_input():
    S = charts.plane()
    with pytest.raises(VelocityError, match="Surface"):
        SurfaceVelocity("plane", (0, 0), 0)
    with pytest.raises(VelocityError, match="2 components"):
        SurfaceVelocity(S, (0, 0, 0), 0)
    with pytest.raises(VelocityError, match="3 components"):
        SurfaceVelocity.from_vector(S, [1, 2])
    assert issubclass(VelocityError, SymgeomError)
    V = SurfaceVelocity(S, (0, 0), 0)
    with pytest.raises(AttributeError):
        V.normal = 1


def test_registered_identities_prove():
    res = run(identities=["strain-rate", "continuity", "incompressibility", "rigid-motion-strain"],
              charts=["cylinder", "revolution"], modules=("symgeom.verify.moving_identities",))
    assert len(res) == 8 and {r.status for r in res} == {"proved"}


poly = st.lists(st.integers(min_value=-2, max_value=2), min_size=3, max_size=3)


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(poly, poly, poly, poly)
def test_random_polynomial_monge_and_velocity(hc, v1, v2, vn):
    x, y = sp.symbols("x y", real=True)
    mono = [x**2, x * y, y**2]
    h = sum(c * m for c, m in zip(hc, mono))
    S = Surface([x, y, h], (x, y), name="random-monge")
    comp = lambda cs: sum(c * m for c, m in zip(cs, [1, x, y]))
    V = SurfaceVelocity(S, (comp(v1), comp(v2)), comp(vn))
    assert z(V.strain_rate_extrinsic - V.strain_rate)
    assert z(V.gdg - 2 * V.area_rate)
    assert z(V.strain_rate_trace - V.area_rate)
