"""Scene support shared by the filament models: the filament's units, the RFT solver built on the
cached kernel, time steps, initial shapes, fits and figures (the runners are in the filament
problems' own ``scene`` modules).

Scaling: length L, bend modulus A, drag zeta_perp, so time tau_b = zeta_perp L^4/A; the solver sees
L = A = zeta_perp = 1, zeta_par/zeta_perp, C/A, zeta_r/(zeta_perp L^2) and omega tau_b.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...errors import DynamicsError, SceneError, SymgeomError
from ...scenemodel import number_option, parameter, twist_kept

__all__ = ["AXIS", "FILAMENT_PARAMETERS", "FilamentUnits", "MIN_FILAMENT_POINTS", "PINNED_ENDS", "POINTS_PER_MODE",
           "amplitude_figure", "bend_only_extras", "build_filament", "filament_modules", "filament_units",
           "fit_rate", "grid_points", "initial_amplitude", "initial_deflection", "second_half", "solve_filament",
           "solve_times", "tip_slides"]


@dataclass(frozen=True)
class FilamentUnits:
    """Nondimensionalisation of a filament: L, A, zeta_perp -> 1; time tau_b = zeta_perp L^4/A."""

    L: float
    A: float
    zeta_perp: float

    @property
    def tau(self):
        return self.zeta_perp * self.L**4 / self.A


def filament_units(plan):
    return FilamentUnits(parameter(plan, "L"), parameter(plan, "A"), parameter(plan, "zeta_perp"))


def build_filament(plan, ctx, *, twist: bool, base, tip, n: int, flow=None):
    """(Filament, FilamentParams, cached-kernel record) in the solver's units (L = A = zeta_perp = 1)."""
    from ...problems.rft_filament.solver import Filament, FilamentParams
    from .kernels import filament_recipe
    u = filament_units(plan)
    zpar = parameter(plan, "zeta_par", 0.5 * u.zeta_perp) / u.zeta_perp
    if twist:
        C = parameter(plan, "C") / u.A
        zr = parameter(plan, "zeta_r") / (u.zeta_perp * u.L**2)
    else:                     # twist dropped: no twist modulus in the kernel, Omega_3 not evolved
        C, zr = 0.0, 1.0
    p = FilamentParams(A=1.0, C=C, zeta_perp=1.0, zeta_par=zpar, zeta_r=zr, L=1.0, n=n)
    kern = ctx.cache.get(filament_recipe(twist=twist))
    kernel = kern.adapter() if twist else kern.adapter(bend_only_extras(n))
    rod = Filament(p, base=base, tip=tip, twist=twist, kernel=kernel, flow=flow)
    return rod, p, kern


def bend_only_extras(n):
    # with the bend-only energy the shape equations do not involve Omega_3: it is not evolved
    return {"twist_rate": lambda **kw: np.zeros(n)}


def second_half(t):
    """Start of the fit window: the second half of the saved times, at least two of them."""
    return max(0, min(len(t) // 2, len(t) - 2))


def fit_rate(t, y):
    k = second_half(t)
    return float(np.polyfit(t[k:], np.log(np.abs(y[k:])), 1)[0])


def solve_times(plan, u, t_end, steps, dt=None):
    """(t_end, dt) in the solver's units from question.t_end / steps / dt (SI); defaults t_end, steps
    (or dt when ``dt`` is given: the default step, SI)."""
    T = number_option(plan, "t_end", t_end) / u.tau
    if dt is not None and "steps" not in plan.scene.options:
        return T, number_option(plan, "dt", dt) / u.tau
    steps = number_option(plan, "steps", steps, int)
    return T, number_option(plan, "dt", T * u.tau / steps) / u.tau


def solve_filament(rod, r0, Om0, T, dt, ctx, save_every):
    """rod.solve with the solver's own progress bar; a failure keeps the last good state (err.state)."""
    try:
        return rod.solve(r0, Om0, T, dt, save_every=save_every, progress=ctx.show_progress)
    except DynamicsError as e:
        err = DynamicsError(f"filament run failed (solver units: L = A = zeta_perp = 1, dt = {dt:.3g}): {e}")
        err.state = getattr(e, "state", None)
        raise err from e


def amplitude_figure(arrays, ylabel, key="tip_amplitude", log=True):
    def fig(plt):
        f, ax = plt.subplots(figsize=(5, 3.5))
        (ax.semilogy if log else ax.plot)(arrays["t"], arrays[key])
        ax.set_xlabel("t (s)")
        ax.set_ylabel(ylabel)
        f.tight_layout()
        return key, f
    return fig


PINNED_ENDS = ("clamped", "hinged")


POINTS_PER_MODE = 8
"""A relaxation from bending mode m needs question.n >= POINTS_PER_MODE m Chebyshev points (measured: at
n = 8 m every end pair's decay rate of modes 1-4 is at the time-stepping error, 1.6e-7 with SBDF3 and 100
steps; at n = 16 mode 3 is off by up to 5.5e-6, mode 4 by 6e-5)."""


MIN_FILAMENT_POINTS = 8
"""The filament solver's smallest grid (FilamentParams.n)."""


AXIS = (0.0, 0.0, 1.0)
"""The straight rod's axis: a sliding end slides along it."""


def tip_slides(base: str, tip: str) -> bool:
    """Both ends pinned (clamped or hinged): the tip slides along the axis.

    An inextensible rod pinned at both ends a fixed distance apart cannot straighten: a bent shape
    is shorter end to end than its length L (by ~ int h'^2/2 ds), so with both ends held it relaxes
    to the Euler-buckled equilibrium of that end-to-end distance (tension -A (pi/L)^2 for hinged
    ends), not to the straight rod.  The scenes therefore let the tip slide along the axis: its
    transverse position (and, clamped, its direction) stays fixed, its axial position is free and
    no axial force acts on it.  The transverse problem keeps the beam conditions of the two ends,
    so the modes decay at the linear beam rates (e.g. (n pi/L)^4 A/zeta_perp for hinged-hinged).

    >>> tip_slides("hinged", "hinged"), tip_slides("clamped", "free")
    (True, False)
    """
    return base in PINNED_ENDS and tip in PINNED_ENDS


def grid_points(plan, default):
    n = number_option(plan, "n", default, int)
    if n < MIN_FILAMENT_POINTS:
        raise SceneError(f"question.n: the filament solver needs n >= {MIN_FILAMENT_POINTS} Chebyshev points, got {n}")
    return n


def initial_deflection(plan, ends, mode, n, amp):
    """(s, mode shape h with max |h| = 1, beta L, r0) on the solver grid (L = 1): the rod displaced by
    amp * h across the axis, unit speed (:func:`symgeom.problems.rft_filament.rodgrid.graph_state`)."""
    from ...problems.rft_filament.solver import FilamentParams
    from ...problems.rft_filament.rodgrid import chebyshev_grid, graph_state, linear_beam_mode
    s, _ = chebyshev_grid(n, 1.0)
    h, beta = linear_beam_mode(ends, s, 1.0, mode)
    grid = FilamentParams(A=1.0, C=0.0, zeta_perp=1.0, zeta_par=1.0, zeta_r=1.0, L=1.0, n=n)
    try:
        r0 = graph_state(grid, amp * h)
    except SymgeomError as e:
        raise SceneError(f"question.amplitude: {amp:g} L is too large for mode {mode} of a {'-'.join(ends)} rod: "
                         f"{e}") from None
    return s, h, beta, r0


def initial_amplitude(plan, u):
    """The requested deflection in the solver's units: the amplitude (a length, SI metres; written in
    [parameters] or [question]) over L; default 1e-6 L."""
    return parameter(plan, "amplitude", 1e-6 * u.L) / u.L


def filament_modules(plan):
    from .kernels import filament_recipe
    twist = True if plan.model == "filament.twirling.dynamics" else twist_kept(plan)
    return (filament_recipe(twist=twist),)


FILAMENT_PARAMETERS = ("L", "A", "zeta_perp")
