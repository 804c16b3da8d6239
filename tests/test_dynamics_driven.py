"""The driven filament: propulsive force vs sperm number, nonlinear solver vs linear theory."""

import numpy as np
import pytest

from symgeom.problems.driven_filament.linear import linear_force, linear_solution, nonlinear_force


def test_linear_solution_satisfies_its_problem():
    Sp = 3.0
    H = linear_solution(Sp)
    s = np.linspace(0, 1, 7)
    assert np.allclose(H(s, 4), -1j * Sp**4 * H(s), atol=1e-9)
    assert abs(H(np.array([0.0]))[0] - 1) < 1e-12 and abs(H(np.array([0.0]), 1)[0]) < 1e-12
    assert abs(H(np.array([1.0]), 2)[0]) < 1e-9 and abs(H(np.array([1.0]), 3)[0]) < 1e-9


def test_small_sperm_number_limit():
    """Sp -> 0: the rod moves rigidly, the flapping ~ Sp^4 and the force ~ Sp^8 -> tiny."""
    assert abs(linear_force(0.3)) < 1e-3 * abs(linear_force(3.0))


@pytest.mark.parametrize("Sp", [2.0, 4.0])
def test_nonlinear_force_matches_linear_theory(Sp):
    gl, gn = linear_force(Sp), nonlinear_force(Sp)
    assert abs(gn / gl - 1) < 5e-3
    assert gl > 0   # the filament pushes the fluid towards +z, away from the base
