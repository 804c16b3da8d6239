"""The nonlinear solvers reproduce the linear theory (the rows the problems register for symgeom reproduce)."""

import pytest

from symgeom.problems.flat_membrane.rows import membrane_mode_rate
from symgeom.problems.twirling.rows import twirl_growth, twist_profile_error


@pytest.mark.parametrize("frac", [0.95, 1.05])
def test_twirling_growth_and_precession_match_the_eigenproblem(frac):
    g, w, gl, wl = twirl_growth(frac)
    assert abs(g / gl - 1) < 1e-3
    assert abs(w / wl - 1) < 1e-3
    assert (g > 0) == (frac > 1)   # decays below onset, grows above


def test_membrane_mode_row():
    assert abs(membrane_mode_rate() + 0.25) < 1e-6


def test_twist_profile_row():
    assert twist_profile_error() < 1e-6


def test_rows_registered():
    from symgeom.reproduce.rows import all_rows
    ids = {r.id for r in all_rows()}
    for i in ("dynamics.free_free_decay", "dynamics.clamped_free_decay", "dynamics.twirl_growth.w0.95",
              "dynamics.twirl_growth.w1.05", "dynamics.twist_profile_error", "dynamics.membrane_mode_rate"):
        assert i in ids
