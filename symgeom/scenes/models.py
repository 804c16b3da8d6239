"""The model runners of scenes: SI parameters in, solver in its own units, SI results out.

:data:`MODELS` maps each model id a :func:`~symgeom.scenes.plan.plan` can choose to a
:class:`Model` (required and optional parameters, runner).  A runner takes the plan and a
:class:`RunContext` (the generated-module cache, the progress factory) and returns a
:class:`ModelOutput`: a JSON-able ``summary`` with the SI numbers and the comparison with the linear
theory where there is one, ``arrays`` for ``arrays.npz``, and figure callables ``f(plt) -> (stem,
figure)`` drawn by :mod:`symgeom.scenes.run` when matplotlib is installed.

``filament.flow`` runs a free filament in a linear background flow (simple shear or extension,
:mod:`symgeom.dynamics.flows`) against Jeffery's rotation and the RFT tension.

Generated modules (:meth:`Model.modules`, served by the cache): the filament dynamics models take
``filament_rft`` with twist (Kirchhoff) or the bend-only ``filament_rft_bend`` when the plan drops
twist (the motor-driven run always keeps it); ``membrane.flat.dynamics`` takes ``membrane_monge``
or, without tension, ``membrane_monge_bend``; the tube models take ``tube`` unless the plan drops
the solvent; the linear filament, ripple and tether models need none.

Scalings (each runner's docstring repeats its own):

* filaments: length L, bend modulus A, drag zeta_perp, so time tau_b = zeta_perp L^4/A; the solver
  sees L = A = zeta_perp = 1, zeta_par/zeta_perp, C/A, zeta_r/(zeta_perp L^2) and omega tau_b;
* flat membrane: length ell = L_box/(2 pi), energy kappa, viscosity eta, time eta ell^3/kappa,
  tension gamma ell^2/kappa;
* tube: q a, pbar = p a^3/kappa, l_SD/a = eta_s/(eta a); rates in kappa/(mu a^2) are converted with
  lambda = -kappa E/(2 mu a^2 + eta a^3/(Lambda/a)) (eq. polygrowth multiplied out, so that either
  viscosity may be dropped by the plan).

Examples
--------
>>> sorted(MODELS)[:3]
['filament.driven', 'filament.flow', 'filament.relaxation']
>>> MODELS['tube.tether'].required
('kappa', 'gamma')
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Callable, Mapping

import numpy as np

from ..errors import DynamicsError, SymgeomError
from .scene import SceneError

__all__ = ["Model", "ModelOutput", "RunContext", "MODELS", "get_model", "check_parameters", "admit", "unused_inputs",
           "tip_slides", "RELAXATION_ENDS", "POINTS_PER_MODE", "MAX_RATE_STEP", "DRIVEN_MAX_AMPLITUDE", "MIN_FILAMENT_POINTS", "MIN_TWIRLING_POINTS",
           "AXIS"]


@dataclass(frozen=True)
class ModelOutput:
    """What a runner returns: ``summary`` (JSON scalars/lists), ``arrays`` (name -> ndarray) and
    ``figures`` (callables ``f(plt) -> (stem, matplotlib Figure)``)."""

    summary: Mapping
    arrays: Mapping = field(default_factory=dict)
    figures: tuple = ()


@dataclass(frozen=True)
class RunContext:
    """Services a runner may use: the kernel ``cache`` (:class:`~symgeom.scenes.cache.KernelCache`)
    and ``progress`` (a factory ``(total, label) -> bar``); ``show_progress`` is passed on to the
    solvers that draw their own bar."""

    cache: object
    progress: Callable = None
    show_progress: bool = False

    def bar(self, total: int, label: str):
        from .progress import NullProgress
        return (self.progress or NullProgress)(total, label)


@dataclass(frozen=True)
class Model:
    """A model: what it reads, which scenes it can run, and its ``run(plan, ctx)``.

    Parameters
    ----------
    id : str
        The model id a plan names (``filament.relaxation``, ...).
    required, optional : tuple of str
        SI parameters the runner reads (required ones must be present and positive).
    run : callable
        ``run(plan, ctx) -> ModelOutput``.
    description : str
    recipes : callable, optional
        ``recipes(plan)``: the generated-module recipes it needs.
    options : tuple of str
        The [question] options the runner reads.  A runner reading anything it does not declare
        (parameter or option) is a programming error (:class:`~symgeom.errors.SymgeomError`), so the
        declaration is what the runner uses.
    boundaries : tuple of tuple, optional
        The boundary conditions it runs, each a tuple of the object's boundary values in the order
        of :data:`symgeom.scenes.spec.BOUNDARY` (filament: ``(base, tip)``); None: any the format
        accepts.
    boundary_note : str
        Why other boundary conditions are refused (printed with the refusal).
    check : callable, optional
        ``check(plan) -> tuple of warnings``: the model's own plan-time checks (it raises
        :class:`~symgeom.scenes.scene.SceneError` for what the runner cannot do).  The runner
        calls the same setup code, so a plan that passes runs.
    notes : tuple of (str, str)
        Why the model does not read a value a user might give it (added to that value's warning).
    """

    id: str
    required: tuple
    optional: tuple
    run: Callable
    description: str = ""
    recipes: Callable = None
    options: tuple = ()
    boundaries: tuple | None = None
    boundary_note: str = ""
    check: Callable = None
    notes: tuple = ()

    def modules(self, plan) -> tuple:
        """The generated-module recipes (:mod:`symgeom.scenes.cache`) this model needs for ``plan``."""
        return tuple(self.recipes(plan)) if self.recipes is not None else ()

    @property
    def consumes(self) -> frozenset:
        """Every parameter and option name the runner may read."""
        return frozenset(self.required) | frozenset(self.optional) | frozenset(self.options)


# ------------------------------------------------------------------------------ helpers
def _declared(plan, name, kind):
    """The runner reads ``name``: it must be declared by the plan's model (or resolved by the plan)."""
    m = MODELS.get(plan.model)
    if m is None:
        return
    names = (m.required + m.optional) if kind == "parameter" else m.options
    if name not in names and not (kind == "option" and name in plan.options):
        raise SymgeomError(f"model {m.id} reads {kind} {name!r}, which it does not declare "
                           f"({kind}s declared: {', '.join(names) or 'none'})")


def _par(plan, name, default=None):
    _declared(plan, name, "parameter")
    p = plan.scene.parameters
    if name in p:
        return float(p[name])
    if default is None:
        raise SceneError(f"model {plan.model}: parameter {name!r} is missing from scene {plan.scene.name!r}")
    return float(default)


def _opt(plan, name, default=None):
    """A run option: the plan's options first, then the scene's [question] options."""
    _declared(plan, name, "option")
    if name in plan.options:
        return plan.options[name]
    return plan.scene.options.get(name, default)


def _num(plan, name, default, kind=float, positive=True):
    v = _opt(plan, name, default)
    try:
        x = kind(v)
    except (TypeError, ValueError):
        raise SceneError(f"question.{name}: {v!r} is not a number") from None
    if kind is int and x != float(v):
        raise SceneError(f"question.{name}: {v!r} is not an integer")
    if positive and not (x > 0 and math.isfinite(x)):
        raise SceneError(f"question.{name}: must be positive, got {v!r}")
    return x


def _twist_kept(plan) -> bool:
    if "twist" in plan.options:
        return bool(plan.options["twist"])
    return "twist" in plan.kept()


def check_parameters(plan) -> Model:
    """The plan's model, after checking the required parameters are present, finite and positive."""
    model = get_model(plan.model)
    p = plan.scene.parameters
    missing = [k for k in model.required if k not in p]
    if missing:
        raise SceneError(f"model {model.id}: scene {plan.scene.name!r} lacks parameter(s) {', '.join(missing)} "
                         f"(required: {', '.join(model.required)})")
    for k in model.required:
        v = p[k]
        if not (math.isfinite(v) and v > 0) and not (k == "gamma" and v == 0):
            raise SceneError(f"parameters.{k}: model {model.id} needs a positive finite value, got {v!r}")
    return model


def _kv(**kw):
    """JSON-able floats (nan/inf -> strings)."""
    out = {}
    for k, v in kw.items():
        if isinstance(v, (float, np.floating)):
            v = float(v)
            out[k] = v if math.isfinite(v) else str(v)
        elif isinstance(v, (np.integer,)):
            out[k] = int(v)
        else:
            out[k] = v
    return out


def _rel(a, b):
    return abs(a / b - 1.0) if b else float("inf")


# ------------------------------------------------------------------------------ filaments
@dataclass(frozen=True)
class _FilamentUnits:
    """Nondimensionalisation of a filament: L, A, zeta_perp -> 1; time tau_b = zeta_perp L^4/A."""

    L: float
    A: float
    zeta_perp: float

    @property
    def tau(self):
        return self.zeta_perp * self.L**4 / self.A


def _units(plan):
    return _FilamentUnits(_par(plan, "L"), _par(plan, "A"), _par(plan, "zeta_perp"))


def _filament(plan, ctx, *, twist: bool, base, tip, n: int, flow=None):
    """(Filament, FilamentParams, cached-kernel record) in the solver's units (L = A = zeta_perp = 1)."""
    from ..dynamics.filament import Filament, FilamentParams
    from .cache import filament_recipe
    u = _units(plan)
    zpar = _par(plan, "zeta_par", 0.5 * u.zeta_perp) / u.zeta_perp
    if twist:
        C = _par(plan, "C") / u.A
        zr = _par(plan, "zeta_r") / (u.zeta_perp * u.L**2)
    else:                     # twist dropped: no twist modulus in the kernel, Omega_3 not evolved
        C, zr = 0.0, 1.0
    p = FilamentParams(A=1.0, C=C, zeta_perp=1.0, zeta_par=zpar, zeta_r=zr, L=1.0, n=n)
    kern = ctx.cache.get(filament_recipe(twist=twist))
    kernel = kern.adapter() if twist else kern.adapter(_bend_only_extras(n))
    rod = Filament(p, base=base, tip=tip, twist=twist, kernel=kernel, flow=flow)
    return rod, p, kern


def _bend_only_extras(n):
    # with the bend-only energy the shape equations do not involve Omega_3: it is not evolved
    return {"twist_rate": lambda **kw: np.zeros(n)}


def _boundary(plan, name, default):
    """An end condition: the plan's resolved option (e.g. motor -> clamped) or the scene's boundary."""
    if name in plan.options:
        return str(plan.options[name])
    return str(plan.scene.boundary.get(name, default))


MIN_TWIRLING_POINTS = 16
"""Smallest collocation size of the twirling eigenproblem (n = 16: omega_c to 4e-4; n = 6 is off by 50 %)."""


def _twirling_points(plan):
    n = _num(plan, "n", 48, int)
    if n < MIN_TWIRLING_POINTS:
        raise SceneError(f"question.n: the twirling eigenproblem needs n >= {MIN_TWIRLING_POINTS} collocation points "
                         f"(at n = 6 the onset is off by 50 %), got {n}")
    return n


def _check_twirling(plan):
    _twirling_points(plan)
    return ()


def run_twirling(plan, ctx) -> ModelOutput:
    """Linear stability of a twirled filament (Sec. III F): onset and the mode at omega0.

    Scaling: Wr = zeta_r omega L^2/A, sigma = sigma~ A/(zeta_perp L^4) (:mod:`symgeom.stability.twirling`;
    C and zeta_par cancel from the linear shape equation).  Returns omega_c (rad/s), chi (1/s), omega0/omega_c,
    the growth rate -Im sigma and precession Re sigma of the least-stable mode at omega0 (SI).
    """
    from ..stability import twirling as tw
    u = _units(plan)
    zr, w0 = _par(plan, "zeta_r"), _par(plan, "omega0")
    base = _boundary(plan, "base", "clamped")
    base = {"motor": "clamped"}.get(base, base)
    n = _twirling_points(plan)
    wscale = u.A / (zr * u.L**2)            # omega = Wr * wscale
    o = tw.onset(n=n, base=base)
    W0 = w0 / wscale

    def least(W):
        ev = tw.spectrum(W, n, base)
        ev = ev[np.abs(ev) > tw.NEUTRAL_TOL]
        return ev[0]
    sig = least(W0)
    Ws = np.linspace(0.25, 2.0, int(_num(plan, "points", 24, int))) * o.omega_c
    with ctx.bar(len(Ws), "twirling spectrum") as bar:
        ev = []
        for W in Ws:
            ev.append(least(W))
            bar.advance()
    ev = np.array(ev)
    omega_c = o.omega_c * wscale
    growth = -sig.imag / u.tau
    summary = _kv(omega_c=omega_c, omega_c_dimensionless=o.omega_c, chi=o.chi / u.tau, chi_dimensionless=o.chi,
                  omega0=w0, omega0_over_omega_c=w0 / omega_c, growth_rate=growth, precession=sig.real / u.tau,
                  stable=bool(growth <= 0), base=base, n=n, tau_b=u.tau,
                  note="omega_c = Wr_c A/(zeta_r L^2), chi = chi~ A/(zeta_perp L^4); xi ~ exp(i sigma t), growth = -Im sigma")
    arrays = {"omega": Ws * wscale, "growth_rate": -ev.imag / u.tau, "precession": ev.real / u.tau}

    def fig(plt):
        f, ax = plt.subplots(figsize=(5, 3.5))
        ax.plot(arrays["omega"] / omega_c, arrays["growth_rate"] * u.tau, "-o", ms=3)
        ax.axhline(0, color="k", lw=0.5)
        ax.axvline(w0 / omega_c, color="r", ls="--", lw=0.8, label="omega0")
        ax.set_xlabel("omega / omega_c")
        ax.set_ylabel("growth rate x zeta_perp L^4/A")
        ax.legend()
        f.tight_layout()
        return "growth_rate", f
    return ModelOutput(summary, arrays, (fig,))


def _second_half(t):
    """Start of the fit window: the second half of the saved times, at least two of them."""
    return max(0, min(len(t) // 2, len(t) - 2))


def _fit_rate(t, y):
    k = _second_half(t)
    return float(np.polyfit(t[k:], np.log(np.abs(y[k:])), 1)[0])


def _times(plan, u, t_end, steps, dt=None):
    """(t_end, dt) in the solver's units from question.t_end / steps / dt (SI); defaults t_end, steps
    (or dt when ``dt`` is given: the default step, SI)."""
    T = _num(plan, "t_end", t_end) / u.tau
    if dt is not None and "steps" not in plan.scene.options:
        return T, _num(plan, "dt", dt) / u.tau
    steps = _num(plan, "steps", steps, int)
    return T, _num(plan, "dt", T * u.tau / steps) / u.tau


def _twirling_dynamics_setup(plan):
    u = _units(plan)
    n = _grid_points(plan, 20)
    amp = _amplitude(plan, u)
    _, _, _, r0 = _initial_deflection(plan, ("clamped", "free"), 1, n, amp)
    T, dt = _times(plan, u, 0.6 * u.tau, None, dt=2e-4 * u.tau)
    return u, n, amp, r0, T, dt


def _check_twirling_dynamics(plan):
    _twirling_dynamics_setup(plan)
    return ()


def run_twirling_dynamics(plan, ctx) -> ModelOutput:
    """Nonlinear run of a filament driven by a motor at rate omega0 (Sec. III F, eqs. reqn, twisteqn).

    Scaling: L = A = zeta_perp = 1, time tau_b = zeta_perp L^4/A; the motor rate omega0 tau_b, the twist
    profile started at its steady state zeta_r omega0 (s - L)/C (eq. ExTwistProfile).  Returns the tip
    growth rate and precession (SI, fitted over the second half) vs the linear eigenproblem.
    """
    from ..dynamics.filament import End
    from ..stability import twirling as tw
    u, n, amp, r0, T, dt = _twirling_dynamics_setup(plan)
    w0 = _par(plan, "omega0")
    zr = _par(plan, "zeta_r")
    W = zr * w0 * u.L**2 / u.A
    rod, p, kern = _filament(plan, ctx, twist=True, base=End("clamped", omega=w0 * u.tau), tip=End("free"), n=n)
    Om0 = p.zeta_r * (w0 * u.tau) * (rod.s - p.L) / p.C
    res = _solve(rod, r0, Om0, T, dt, ctx, save_every=max(1, int(round(0.01 / dt))))
    xi = res.r[:, 0, -1] + 1j * res.r[:, 1, -1]
    growth = _fit_rate(res.t, xi)
    k = _second_half(res.t)
    prec = float(np.polyfit(res.t[k:], np.unwrap(np.angle(xi))[k:], 1)[0])
    ev = tw.spectrum(W, 48, "clamped")
    sig = ev[np.abs(ev) > tw.NEUTRAL_TOL][0]
    summary = _kv(growth_rate=growth / u.tau, precession=prec / u.tau, linear_growth_rate=-sig.imag / u.tau,
                  linear_precession=sig.real / u.tau, growth_rel_diff=_rel(growth, -sig.imag), Wr=W,
                  amplitude=amp * u.L, steps=res.nsteps, dt=dt * u.tau, t_end=T * u.tau, n=n, max_length_drift=float(res.length_drift.max()),
                  tau_b=u.tau)
    arrays = {"t": res.t * u.tau, "tip_amplitude": np.abs(xi) * u.L, "r": res.r * u.L, "Omega3": res.Omega3 / u.L}
    return ModelOutput(summary, arrays, (_amplitude_figure(arrays, "tip amplitude |x + i y|(L) (m)"),))


def _solve(rod, r0, Om0, T, dt, ctx, save_every):
    """rod.solve with the solver's own progress bar; a failure keeps the last good state (err.state)."""
    try:
        return rod.solve(r0, Om0, T, dt, save_every=save_every, progress=ctx.show_progress)
    except DynamicsError as e:
        err = DynamicsError(f"filament run failed (solver units: L = A = zeta_perp = 1, dt = {dt:.3g}): {e}")
        err.state = getattr(e, "state", None)
        raise err from e


def _amplitude_figure(arrays, ylabel, key="tip_amplitude", log=True):
    def fig(plt):
        f, ax = plt.subplots(figsize=(5, 3.5))
        (ax.semilogy if log else ax.plot)(arrays["t"], arrays[key])
        ax.set_xlabel("t (s)")
        ax.set_ylabel(ylabel)
        f.tight_layout()
        return key, f
    return fig


#: end conditions a relaxation runs, (base, tip); two pinned ends make the tip slide along the axis
RELAXATION_ENDS = tuple((b, t) for b in ("free", "clamped", "hinged") for t in ("free", "clamped", "hinged"))
_PINNED = ("clamped", "hinged")
POINTS_PER_MODE = 8
"""A relaxation from bending mode m needs question.n >= POINTS_PER_MODE m Chebyshev points (measured: at
n = 8 m every end pair's decay rate of modes 1-4 is at the time-stepping error, 1.6e-7 with SBDF3 and 100
steps; at n = 16 mode 3 is off by up to 5.5e-6, mode 4 by 6e-5)."""
MIN_FILAMENT_POINTS = 8
"""The filament solver's smallest grid (FilamentParams.n)."""
AXIS = (0.0, 0.0, 1.0)
"""The straight rod's axis: a sliding end slides along it."""
MAX_RATE_STEP = 0.5
"""A relaxation needs (decay rate) x dt <= 0.5: beyond it the second-order step's amplification factor of
the mode is complex (BDF2: 1 + 2 rate dt < 0 in z = -rate dt), the amplitude oscillates and can change sign."""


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
    return base in _PINNED and tip in _PINNED


def _grid_points(plan, default):
    n = _num(plan, "n", default, int)
    if n < MIN_FILAMENT_POINTS:
        raise SceneError(f"question.n: the filament solver needs n >= {MIN_FILAMENT_POINTS} Chebyshev points, got {n}")
    return n


def _initial_deflection(plan, ends, mode, n, amp):
    """(s, mode shape h with max |h| = 1, beta L, r0) on the solver grid (L = 1): the rod displaced by
    amp * h across the axis, unit speed (:func:`symgeom.dynamics.rodgrid.graph_state`)."""
    from ..dynamics.filament import FilamentParams
    from ..dynamics.rodgrid import _cheb, graph_state, linear_beam_mode
    s, _ = _cheb(n, 1.0)
    h, beta = linear_beam_mode(ends, s, 1.0, mode)
    grid = FilamentParams(A=1.0, C=0.0, zeta_perp=1.0, zeta_par=1.0, zeta_r=1.0, L=1.0, n=n)
    try:
        r0 = graph_state(grid, amp * h)
    except SymgeomError as e:
        raise SceneError(f"question.amplitude: {amp:g} L is too large for mode {mode} of a {'-'.join(ends)} rod: "
                         f"{e}") from None
    return s, h, beta, r0


def _amplitude(plan, u):
    """The requested deflection in the solver's units: the amplitude (a length, SI metres; written in
    [parameters] or [question]) over L; default 1e-6 L."""
    return _par(plan, "amplitude", 1e-6 * u.L) / u.L


def _relaxation_setup(plan):
    """Ends, mode, grid and initial shape of a relaxation, checked (plan time and run time)."""
    u = _units(plan)
    ends = (_boundary(plan, "base", "clamped"), _boundary(plan, "tip", "free"))
    mode = _num(plan, "mode", 1, int)
    n = _grid_points(plan, 24)
    need = max(MIN_FILAMENT_POINTS, POINTS_PER_MODE * mode)
    if n < need:
        raise SceneError(f"question.n: bending mode {mode} needs n >= {need} Chebyshev points ({POINTS_PER_MODE} per "
                         f"mode) to resolve its shape and decay rate, got {n}")
    amp = _amplitude(plan, u)
    s, h, beta, r0 = _initial_deflection(plan, ends, mode, n, amp)
    T, dt = _times(plan, u, u.tau / beta**4, 200)
    if beta**4 * dt > MAX_RATE_STEP:
        raise SceneError(f"question.{'dt' if 'dt' in plan.scene.options else 'steps'}: the mode decays at rate "
                         f"{beta**4 / u.tau:.3g} 1/s, and rate x dt = {beta**4 * dt:.3g} > {MAX_RATE_STEP:g}: the "
                         f"time stepping would not follow the decay (its amplitude factor per step turns "
                         f"oscillatory); use dt <= {MAX_RATE_STEP / beta**4 * u.tau:.3g} s")
    return u, ends, mode, n, amp, h, beta, r0, T, dt


def _check_relaxation(plan):
    _relaxation_setup(plan)
    return ()


def run_relaxation(plan, ctx) -> ModelOutput:
    """Relaxation of a bending mode of a filament (Sec. III E; eq. reqn, nonlinear RFT).

    The rod starts displaced across its axis by ``amplitude`` times the n-th linear beam mode of its
    (base, tip) ends (``question.mode``, default 1; max |displacement| = amplitude, SI metres) and
    relaxes; the decay rate of its projection on the mode is compared with (beta_n L)^4 A/(zeta_perp L^4).
    Both ends pinned (clamped or hinged): the tip slides along the axis (:func:`tip_slides`).

    Scaling: L = A = zeta_perp = 1, time tau_b = zeta_perp L^4/A; twist (C/A, zeta_r/(zeta_perp L^2))
    only when the plan keeps it -- otherwise the kernel is the bend-only one and Omega_3 is not
    evolved.  Returns the measured decay rate (SI) vs the linear one, and E(t).
    """
    from ..dynamics.filament import End
    u, ends, mode, n, amp, phi, beta, r0, T, dt = _relaxation_setup(plan)
    twist = _twist_kept(plan)
    slides = tip_slides(*ends)
    rod, p, kern = _filament(plan, ctx, twist=twist, base=End(ends[0]),
                             tip=End(ends[1], slide=AXIS if slides else None), n=n)
    res = _solve(rod, r0, None, T, dt, ctx, save_every=max(1, int(round(T / dt / 20))))
    w = rod.weights                  # Clenshaw-Curtis weights of the solver's grid
    norm = float(w @ (phi * phi))
    proj = np.array([w @ (r[0] * phi) for r in res.r]) / norm       # = amp at t = 0 (r0[0] = amp phi)
    measured = -np.log(proj[-1] / proj[0]) / res.t[-1]
    energy = np.array([rod.energy(r, Om) for r, Om in zip(res.r, res.Omega3)])
    lin = beta**4
    summary = _kv(decay_rate=measured / u.tau, linear_decay_rate=lin / u.tau, rel_diff=_rel(measured, lin),
                  decay_rate_dimensionless=measured, beta=beta, mode=mode, ends="-".join(ends), tip_slides=slides,
                  twist=twist, steps=res.nsteps, dt=dt * u.tau, t_end=T * u.tau, n=n, amplitude=amp * u.L,
                  max_length_drift=float(res.length_drift.max()), tau_b=u.tau,
                  energy_ratio=float(energy[-1] / energy[0]) if energy[0] else "nan",
                  kernel=kern.name,
                  note="amplitude: max transverse displacement of the initial shape amplitude x mode (m); "
                       "mode_amplitude: projection int x h ds / int h^2 ds on the mode h (max |h| = 1)")
    arrays = {"t": res.t * u.tau, "mode_amplitude": proj * u.L, "energy": energy * u.A / u.L,
              "r": res.r * u.L, "s": rod.s * u.L}
    return ModelOutput(summary, arrays, (_amplitude_figure(arrays, "mode amplitude (m)", "mode_amplitude"),
                                         _amplitude_figure(arrays, "bending energy (J)", "energy")))


DRIVEN_MAX_AMPLITUDE = 0.2
"""Largest driving amplitude / L of ``filament.driven``: it starts on the linear periodic state and compares
the force with the amplitude^2 theory; at 0.3 L that start is far from a state of the rod and runs at
coarse steps blow up (flagged from 0.1 L)."""


def _driven_setup(plan):
    u = _units(plan)
    eps = _par(plan, "amplitude") / u.L
    if eps > DRIVEN_MAX_AMPLITUDE:
        raise SceneError(f"parameters.amplitude: {eps:.3g} L exceeds {DRIVEN_MAX_AMPLITUDE:g} L -- the driven filament starts "
                         f"on the linear periodic state and compares its force with the small-amplitude theory "
                         f"(amplitude^2); at this amplitude that start is not a state of the rod")
    n = _grid_points(plan, 20)
    periods = _num(plan, "periods", 2, int)
    if periods < 2:
        raise SceneError(f"question.periods: the mean force is averaged over the last period after at least one "
                         f"period of start-up (the run's own velocity needs the step before it): need periods >= 2, "
                         f"got {periods}")
    spp = _num(plan, "steps_per_period", 200, int)
    if spp < 8:
        raise SceneError(f"question.steps_per_period: need >= 8 steps to resolve a period (the force is averaged by "
                         f"the trapezoid rule over the saved steps), got {spp}")
    return n, periods, spp


def _check_driven(plan):
    _driven_setup(plan)
    return ()


def run_driven(plan, ctx) -> ModelOutput:
    """Propulsive force of a filament whose clamped base is oscillated transversely (Sec. III E).

    Scaling: L = A = zeta_perp = 1, omega tau_b = Sp^4 (Sp = L (zeta_perp omega/A)^(1/4)), base amplitude
    eps = amplitude/L.  The mean force along z over the last period g = <F_z> L^4/(A eps^2) is compared with
    :func:`symgeom.dynamics.driven.linear_force`; SI force <F_z> = g A amplitude^2/L^4.
    """
    from ..dynamics.driven import linear_force, linear_solution
    from ..dynamics.filament import End, planar_from_angle
    u = _units(plan)
    omega, amp = _par(plan, "omega"), _par(plan, "amplitude")
    eps = amp / u.L
    Sp = u.L * (u.zeta_perp * omega / u.A) ** 0.25
    twist = _twist_kept(plan)
    n, periods, spp = _driven_setup(plan)
    w = Sp**4
    base = End("clamped", position=(eps, 0.0, 0.0), direction=(0.0, 0.0, 1.0),
               motion=lambda t: (eps * np.cos(w * t), 0.0, 0.0),
               velocity=lambda t: (-eps * w * np.sin(w * t), 0.0, 0.0))
    rod, p, kern = _filament(plan, ctx, twist=twist, base=base, tip=End("free"), n=n)
    H = linear_solution(Sp, p.L)
    r0 = planar_from_angle(p, lambda s: np.arctan(eps * np.real(H(s, 1))))
    r0[0] += eps * np.real(H(np.array([0.0])))[0]
    period = 2 * np.pi / w
    dt = period / spp
    # as symgeom.dynamics.driven.nonlinear_force: one step past the last period, and the run's own
    # velocity (central differences of the saved states) in the drag of the last period
    res = _solve(rod, r0, None, periods * period + dt, dt, ctx, save_every=1)
    wq = rod.weights
    k0 = (periods - 1) * spp
    Fz = []
    for k in range(k0, k0 + spp + 1):
        v = (res.r[k + 1] - res.r[k - 1]) / (2 * dt)
        J = rod.jets(res.r[k])
        t = np.array([J["x_s"], J["y_s"], J["z_s"]])
        t = t / np.linalg.norm(t, axis=0)
        vt = np.sum(t * v, axis=0)
        Fz.append(wq @ (p.zeta_perp * (v - vt * t) + p.zeta_par * vt * t)[2])
    Fz = np.array(Fz)
    g = float(np.sum(0.5 * (Fz[1:] + Fz[:-1])) / (len(Fz) - 1) / eps**2)
    g_lin = linear_force(Sp, zeta_ratio=p.zeta_par)
    scale = u.A * amp**2 / u.L**4
    summary = _kv(sperm_number=Sp, amplitude=amp, mean_force=g * scale, linear_mean_force=g_lin * scale, g=g,
                  g_linear=g_lin,
                  rel_diff=_rel(g, g_lin), twist=twist, n=n, periods=periods, steps_per_period=spp,
                  max_length_drift=float(res.length_drift.max()), tau_b=u.tau,
                  note="<F_z> is the force the filament exerts on the fluid along z, averaged over the last period")
    tt = res.t[k0:k0 + spp + 1] * u.tau
    arrays = {"t": tt, "force_z": Fz * u.A / u.L**2, "r": res.r * u.L}
    return ModelOutput(summary, arrays, (_amplitude_figure(arrays, "F_z on the fluid (N)", "force_z", log=False),))


def run_flow(plan, ctx) -> ModelOutput:
    """A free filament in a linear background flow: see :func:`symgeom.scenes.flow.run_flow`."""
    from .flow import run_flow as run
    return run(plan, ctx)


# ------------------------------------------------------------------------------ flat membrane
def _q_values(plan):
    """The ripple's wavenumbers (1/m): question.q, else the first question.modes box modes 2 pi k/L."""
    q = _opt(plan, "q")
    if q is not None:
        q = np.atleast_1d(np.asarray(q, dtype=float))
    else:
        Lb = _box(plan)
        modes = _num(plan, "modes", 8, int)
        q = 2 * np.pi * np.arange(1, modes + 1) / Lb
    if q.size == 0 or np.any(~(q > 0)) or not np.all(np.isfinite(q)):
        raise SceneError(f"question.q: wavenumbers must be positive and finite, got {q}")
    return q


def _check_ripple(plan):
    _q_values(plan)
    if "q" in plan.scene.options and "modes" in plan.scene.options:
        return ("question.modes: not used -- question.q lists the wavenumbers (modes counts box modes "
                "2 pi k/L only when q is not given)",)
    return ()


def _box(plan):
    if "L" in plan.scene.parameters:
        return _par(plan, "L")
    raise SceneError(f"model {plan.model}: the box size (parameter L) or the wavenumbers (question.q) are needed")


def _tension_kept(plan):
    if "tension" in plan.options:
        return bool(plan.options["tension"])
    return "tension" in plan.kept() and plan.scene.parameters.get("gamma", 0.0) > 0


def run_ripple(plan, ctx) -> ModelOutput:
    """Relaxation rate of a ripple h ~ e^{iqx} on a flat membrane (Sec. IV D, eq. ftot).

    The rate -(kappa q^3 + gamma q)/(4 eta) is the one derived by
    :class:`symgeom.stability.ripple.RippleDerivation` (lambdified, SI throughout; gamma = 0 when the plan
    drops the tension).  Returns rates and relaxation times per q, and the crossover q_c = sqrt(gamma/kappa).
    """
    import sympy as sp

    from ..stability.ripple import RippleDerivation
    R = RippleDerivation()
    tension = _tension_kept(plan)
    kappa, eta = _par(plan, "kappa"), _par(plan, "eta")
    gamma = _par(plan, "gamma", 0.0) if tension else 0.0
    f = sp.lambdify((R.q, R.kappa, R.gamma, R.eta), R.rate, "numpy")
    q = _q_values(plan)
    rate = np.asarray(f(q, kappa, gamma, eta), dtype=float) * np.ones_like(q)
    summary = _kv(rate_formula=str(R.rate), q=[float(x) for x in q], rates=[float(x) for x in rate],
                  relaxation_times=[float(-1 / x) for x in rate], slowest_rate=float(rate.max()),
                  tension=tension, gamma=gamma,
                  q_crossover=math.sqrt(gamma / kappa) if gamma > 0 else "inf",
                  note="hdot/h = -(kappa q^3 + gamma q)/(4 eta) (Sec. IV D); relaxation time -1/rate")
    arrays = {"q": q, "rate": rate}

    def fig(plt):
        fg, ax = plt.subplots(figsize=(5, 3.5))
        ax.loglog(q, -rate, "-o", ms=3)
        ax.set_xlabel("q (1/m)")
        ax.set_ylabel("relaxation rate (1/s)")
        fg.tight_layout()
        return "rate", fg
    return ModelOutput(summary, arrays, (fig,))


def _flat_points(plan):
    n = _num(plan, "n", 16, int)
    if n < 4 or n % 2:
        raise SceneError(f"question.n: the periodic membrane grid needs an even n >= 4 points per side, got {n}")
    return n


def _flat_modes(plan, n):
    modes = _opt(plan, "modes", [[1, 0], [2, 1]])
    try:
        modes = [tuple(int(v) for v in md) for md in modes]
    except (TypeError, ValueError):
        raise SceneError(f"question.modes: a list of [mx, my] pairs expected, got {modes!r}") from None
    for md in modes:
        if max(abs(md[0]), abs(md[1])) >= n // 2:
            raise SceneError(f"question.modes: mode {list(md)} is not resolved by n = {n} points per side "
                             f"(|mx|, |my| < n/2 = {n // 2}); raise question.n")
    return modes


def _check_flat_dynamics(plan):
    _flat_modes(plan, _flat_points(plan))
    return ()


def run_flat_dynamics(plan, ctx) -> ModelOutput:
    """Nonlinear relaxation of a periodic Monge membrane (:mod:`symgeom.dynamics.monge`).

    Scaling: length ell = L/(2 pi) (box 2 pi), kappa = eta = 1, time eta ell^3/kappa, tension gamma ell^2/kappa
    (the kernel without the film force when the plan drops the tension).  Returns the measured rates of
    the listed modes (SI) vs -(kappa q^3 + gamma q)/(4 eta), and E(t) of a run from their sum.
    """
    from ..dynamics.monge import MongeMembrane, MongeParams
    from .cache import monge_recipe
    kappa, eta, Lb = _par(plan, "kappa"), _par(plan, "eta"), _box(plan)
    tension = _tension_kept(plan)
    ell = Lb / (2 * np.pi)
    tscale = eta * ell**3 / kappa
    gamma = _par(plan, "gamma", 0.0) * ell**2 / kappa if tension else 0.0
    n = _flat_points(plan)
    kern = ctx.cache.get(monge_recipe(tension=tension))
    extras = None
    if not tension:
        extras = {"membrane_forces": _no_tension_forces(kern.module)}
    m = MongeMembrane(MongeParams(kappa=1.0, eta=1.0, gamma=gamma, lx=2 * np.pi, ly=2 * np.pi, nx=n, ny=n),
                      kernel=kern.adapter(extras))
    modes = _flat_modes(plan, n)
    amp = _par(plan, "amplitude", 1e-6 * Lb) / ell
    rows = []
    with ctx.bar(len(modes) + 1, "membrane modes") as bar:
        for mx, my in modes:
            meas, lin = m.mode_rate(mx, my, amplitude=amp)
            rows.append((mx, my, meas / tscale, lin / tscale))
            bar.advance()
        X, Y = np.meshgrid(m.x, m.y)
        h0 = sum(amp * np.cos(mx * X + my * Y) for mx, my in modes)
        slow = min(abs(r[3]) for r in rows) * tscale
        T = _num(plan, "t_end", 2.0 / slow * tscale) / tscale
        steps = _num(plan, "steps", 40, int)
        dt = _num(plan, "dt", T / steps * tscale) / tscale
        res = m.solve(h0, T, dt)
        bar.advance()
    # the energy includes gamma x (flat box area), the same for every shape: the relaxation is in the excess
    flat = gamma * (2 * np.pi) ** 2
    excess = np.asarray(res.energy) - flat
    # linear theory of the excess: mode m (equal amplitudes) holds (kappa q^4 + gamma q^2) h^2 ~ q |rate| and
    # decays as exp(2 rate t)
    e_lin = np.array([sum(np.exp(2 * r[3] * tscale * t) * math.hypot(r[0], r[1]) * (-r[3] * tscale) for r in rows)
                      for t in res.t])
    e_lin = excess[0] * e_lin / e_lin[0]
    summary = _kv(modes=[[r[0], r[1]] for r in rows], measured_rates=[r[2] for r in rows],
                  linear_rates=[r[3] for r in rows], max_rel_diff=max(_rel(r[2], r[3]) for r in rows),
                  tension=tension, n=n, box=Lb, amplitude=amp * ell, time_unit=tscale, steps=res.steps,
                  t_end=T * tscale,
                  excess_energy_ratio=float(excess[-1] / excess[0]) if excess[0] else "nan",
                  linear_excess_energy_ratio=float(e_lin[-1] / e_lin[0]),
                  flat_energy=flat * kappa, kernel=kern.name,
                  note="excess energy = E - gamma (box area), E = int (kappa/2 (2H)^2 + gamma) dS; its linear "
                       "theory sum_m E_m exp(2 rate_m t), E_m ~ -q_m rate_m (equal amplitudes)")
    arrays = {"t": res.t * tscale, "energy": res.energy * kappa, "excess_energy": excess * kappa,
              "linear_excess_energy": e_lin * kappa, "h_final": res.h[-1] * ell, "h_initial": res.h[0] * ell}
    return ModelOutput(summary, arrays, (_amplitude_figure(arrays, "E - gamma (box area) (J)", "excess_energy"),))


def _no_tension_forces(module):
    """membrane_forces of the bend-only kernel, completed with a zero film force."""
    from collections import namedtuple
    F = namedtuple("MembraneForces", "bending_force_normal tension_force_normal mean_curvature "
                                     "gaussian_curvature sqrt_g")
    import inspect
    keep = frozenset(inspect.signature(module.membrane_forces).parameters)

    def membrane_forces(**kw):
        r = module.membrane_forces(**{k: v for k, v in kw.items() if k in keep})
        return F(r.bending_force_normal, np.zeros_like(r.bending_force_normal), r.mean_curvature,
                 r.gaussian_curvature, r.sqrt_g)
    return membrane_forces


# ------------------------------------------------------------------------------ tube
def _pbar(plan):
    p = plan.scene.parameters
    kappa, a = _par(plan, "kappa"), _par(plan, "a")
    if "pbar" in plan.options:
        return float(plan.options["pbar"])
    if "pbar" in p:
        return float(p["pbar"])
    if "p" in p:
        return float(p["p"]) * a**3 / kappa
    if "gamma" in p:
        # Laplace balance of the cylinder p a = gamma - kappa/(2 a^2) (eq. gispk, dimensions restored)
        return float(p["gamma"]) * a**2 / kappa - 0.5
    raise SceneError(f"model {plan.model}: one of the parameters pbar, p or gamma is needed")


def _tube_qa(plan):
    """The q a values of the growth-rate curve: question.q_range (or the plan's), question.points."""
    qr = _opt(plan, "q_range", [1e-3, 3.0])
    npts = _num(plan, "points", 400, int)
    try:
        lo, hi = (float(v) for v in qr)
    except (TypeError, ValueError):
        raise SceneError(f"question.q_range: [min, max] of q a expected, got {qr!r}") from None
    if not (0 < lo < hi):
        raise SceneError(f"question.q_range: need 0 < min < max, got {qr!r}")
    return np.linspace(lo, hi, npts)


def _check_tube(plan):
    _tube_qa(plan)
    _pbar(plan)
    return ()


def run_tube(plan, ctx) -> ModelOutput:
    """Pearling (pbar > 0) or buckling (pbar < 0) of a membrane tube (Sec. IV E, eq. polygrowth).

    Uses the cached generated tube module (dynamical factor Lambda/a and E(q) a^4/kappa).  In SI,
    lambda = -kappa E~/(2 mu a^2 + eta a^3/(Lambda/a)) with E~ = x^4 + pbar (x^2 - 1) + 1, x = q a, mu = eta_s
    (dropped terms enter as 0).  Returns the curve, the fastest mode q* a and its rate, the unstable band.
    """
    from .cache import tube_recipe
    kappa, a = _par(plan, "kappa"), _par(plan, "a")
    kept = set(plan.kept())
    names = {t.name for t in plan.terms}
    eta = _par(plan, "eta", 0.0)
    mu = _par(plan, "eta_s", 0.0)
    if plan.options.get("solvent_viscosity") is False or ("solvent-viscosity" in names and "solvent-viscosity" not in kept):
        eta = 0.0
    if plan.options.get("membrane_viscosity") is False or ("membrane-viscosity" in names and "membrane-viscosity" not in kept):
        mu = 0.0
    if eta == 0 and mu == 0:
        raise SceneError(f"model {plan.model}: no dissipation left (eta and eta_s both zero or dropped)")
    pbar = _pbar(plan)
    x = _tube_qa(plan)
    E = x**4 + pbar * (x - 1) * (x + 1) + 1
    if eta > 0:                   # the solvent's dynamical factor: the generated tube module
        kern = ctx.cache.get(tube_recipe()).module
        La = np.asarray(kern.dynamical_factor(x))
        lam = -kappa * E / (2 * mu * a**2 + eta * a**3 / La)
    else:                         # solvent dropped: no module needed
        La = np.full_like(x, np.inf)
        lam = -kappa * E / (2 * mu * a**2)
    k = int(np.argmax(lam))
    unstable = x[lam > 0]
    lsd = mu / eta if eta > 0 else float("inf")
    p_all = plan.scene.parameters
    lsd_scene = (p_all["eta_s"] / p_all["eta"]) if ("eta_s" in p_all and p_all.get("eta", 0) > 0) else lsd
    check = None
    if eta > 0 and mu > 0:        # cross-check against the generated growth_rate (units kappa/(mu a^2))
        ref = np.asarray(kern.growth_rate(x, pbar, lsd / a)) * kappa / (mu * a**2)
        check = float(np.max(np.abs(ref - lam)) / max(np.max(np.abs(ref)), 1e-300))
    summary = _kv(pbar=pbar, lsd_over_a=lsd_scene / a, membrane_viscosity=bool(mu > 0), solvent_viscosity=bool(eta > 0),
                  fastest_qa=float(x[k]), fastest_rate=float(lam[k]),
                  unstable=bool(lam[k] > 0), unstable_band=[float(unstable.min()), float(unstable.max())]
                  if unstable.size else [], eta=eta, eta_s=mu, generated_rel_check=check,
                  note="eta, eta_s: the viscosities the rate uses (0 when the plan drops them); lsd_over_a: the scene's",
                  instability="pearling" if pbar > 0 else "buckling",
                  pearling_threshold="pbar > 1", buckling_threshold="pbar < -2(1 + sqrt 2) = -4.828",
                  rate_unit=kappa / (mu * a**2) if mu > 0 else kappa / (eta * a**3))
    arrays = {"qa": x, "rate": lam, "Lambda_over_a": La}

    def fig(plt):
        fg, ax = plt.subplots(figsize=(5, 3.5))
        ax.plot(x, lam)
        ax.axhline(0, color="k", lw=0.5)
        ax.set_xlabel("q a")
        ax.set_ylabel("growth rate (1/s)")
        fg.tight_layout()
        return "growth_rate", fg
    return ModelOutput(summary, arrays, (fig,))


def run_tether(plan, ctx) -> ModelOutput:
    """A tether pulled from a membrane (Sec. IV C): R = sqrt(kappa/(2 gamma)), F = 2 pi sqrt(2 kappa gamma).

    The axial force is 2 pi R times the axial stress gamma + kappa/(2 R^2); at the equilibrium radius
    R = sqrt(kappa/(2 gamma)) it is 2 pi sqrt(2 kappa gamma) = 4 pi gamma R (the review's eq. Ftether
    prints 4 pi gamma, which lacks the factor R: not a force).
    """
    kappa, gamma = _par(plan, "kappa"), _par(plan, "gamma")
    R = math.sqrt(kappa / (2 * gamma))
    F = 2 * math.pi * math.sqrt(2 * kappa * gamma)
    Fb = 2 * math.pi * R * (gamma + kappa / (2 * R**2))
    summary = _kv(radius=R, force=F, force_from_stress=Fb, force_over_4pi_gamma_R=F / (4 * math.pi * gamma * R),
                  note="F = 2 pi R (gamma + kappa/(2 R^2)) at R = sqrt(kappa/(2 gamma)) = 2 pi sqrt(2 kappa gamma) "
                       "= 4 pi gamma R (the review's eq. Ftether writes 4 pi gamma: a force needs the factor R)")
    return ModelOutput(summary, {}, ())


def _filament_modules(plan):
    from .cache import filament_recipe
    twist = True if plan.model == "filament.twirling.dynamics" else _twist_kept(plan)
    return (filament_recipe(twist=twist),)


def _monge_modules(plan):
    from .cache import monge_recipe
    return (monge_recipe(tension=_tension_kept(plan)),)


def _tube_modules(plan):
    from .cache import tube_recipe
    names = {t.name for t in plan.terms}
    dropped = plan.options.get("solvent_viscosity") is False or (
        "solvent-viscosity" in names and "solvent-viscosity" not in plan.kept())
    return () if dropped else (tube_recipe(),)


_FIL = ("L", "A", "zeta_perp")
_DYN_TIMES = ("t_end", "dt", "steps")
_TWIRL_ENDS = (("motor", "free"), ("clamped", "free"), ("hinged", "free"))
MODELS: Mapping[str, Model] = MappingProxyType({m.id: m for m in (
    Model("filament.twirling", _FIL + ("zeta_r", "omega0"), ("C", "zeta_par"), run_twirling,
          "linear stability of a twirled filament: onset omega_c, whirl rate chi, the mode at omega0",
          options=("n", "points"), boundaries=_TWIRL_ENDS, check=_check_twirling,
          boundary_note="the twirling eigenproblem has a motor base (clamped or hinged) and a free tip (Sec. III F)"),
    Model("filament.twirling.dynamics", _FIL + ("C", "zeta_r", "omega0"), ("zeta_par", "amplitude"),
          run_twirling_dynamics, "nonlinear run of a motor-driven filament: tip growth rate vs the eigenproblem",
          _filament_modules, options=("n",) + _DYN_TIMES, boundaries=_TWIRL_ENDS[:2], check=_check_twirling_dynamics,
          boundary_note="the nonlinear run spins a clamped base and compares with the clamped eigenproblem; a "
                        "hinged motor base is only in the linear model (question = \"stability\")"),
    Model("filament.relaxation", _FIL, ("zeta_par", "C", "zeta_r", "amplitude"), run_relaxation,
          "relaxation of a bending mode: decay rate vs (beta_n L)^4 A/(zeta_perp L^4)", _filament_modules,
          options=("n", "mode") + _DYN_TIMES, boundaries=RELAXATION_ENDS, check=_check_relaxation,
          boundary_note="a relaxation has neither a motor (base = \"motor\" needs omega0 > 0: the twirling "
                        "models) nor a driven base (base = \"driven\" needs omega: filament.driven)"),
    Model("filament.driven", _FIL + ("omega", "amplitude"), ("zeta_par", "C", "zeta_r"), run_driven,
          "propulsive force of a filament with an oscillated base vs the linear theory", _filament_modules,
          options=("n", "periods", "steps_per_period"), boundaries=(("driven", "free"), ("clamped", "free")),
          check=_check_driven,
          boundary_note="the driven filament has a clamped base oscillated across the axis and a free tip "
                        "(the linear theory it is compared with)"),
    Model("filament.flow", _FIL, ("zeta_par", "C", "zeta_r", "shear_rate", "strain_rate"), run_flow,
          "a free filament in a linear flow: rotation in shear vs arctan(rate t), tension in extension",
          _filament_modules, options=("n",) + _DYN_TIMES, boundaries=(("free", "free"),),
          notes=(("amplitude", "the rod starts straight along z: Jeffery's orbit and the extensional tension are "
                               "the straight rod's; bending would need a perturbed shape this model does not set"),
                 ("mode", "the rod starts straight")),
          boundary_note="a filament in a background flow is free at both ends (boundary.base = \"free\", "
                        "tip = \"free\")"),
    Model("membrane.ripple", ("kappa", "eta"), ("gamma", "L"), run_ripple,
          "relaxation rate of a ripple on a flat membrane", options=("q", "modes"), boundaries=(("periodic",),),
          check=_check_ripple),
    Model("membrane.flat.dynamics", ("kappa", "eta", "L"), ("gamma", "amplitude"), run_flat_dynamics,
          "nonlinear Monge-membrane relaxation: mode rates vs the linear rate, energy", _monge_modules,
          options=("n", "modes") + _DYN_TIMES, boundaries=(("periodic",),), check=_check_flat_dynamics),
    Model("tube.pearling", ("kappa", "a"), ("eta", "eta_s", "p", "pbar", "gamma"), run_tube,
          "growth-rate curve of the pearling instability of a membrane tube", _tube_modules,
          options=("q_range", "points"), boundaries=(("infinite",),), check=_check_tube,
          boundary_note="the growth rate is that of an infinite tube at continuous q a (eq. polygrowth); a "
                        "periodic tube's discrete wavenumbers are not modelled"),
    Model("tube.buckling", ("kappa", "a"), ("eta", "eta_s", "p", "pbar", "gamma"), run_tube,
          "growth-rate curve of the buckling instability of a membrane tube", _tube_modules,
          options=("q_range", "points"), boundaries=(("infinite",),), check=_check_tube,
          boundary_note="the growth rate is that of an infinite tube at continuous q a (eq. polygrowth); a "
                        "periodic tube's discrete wavenumbers are not modelled"),
    Model("tube.tether", ("kappa", "gamma"), (), run_tether, "radius and force of a membrane tether",
          boundaries=(("infinite",),), boundary_note="a tether is a long tube pulled from a reservoir vesicle"),
)})


def get_model(model_id: str) -> Model:
    """The registered model ``model_id`` (SceneError naming the known ones otherwise)."""
    try:
        return MODELS[model_id]
    except KeyError:
        raise SceneError(f"unknown model {model_id!r}; known: {', '.join(sorted(MODELS))}") from None



def _boundary_values(scene) -> tuple:
    """The scene's boundary values in the order of spec.BOUNDARY (the format's defaults where not given)."""
    from .spec import BOUNDARY_DEFAULTS, BOUNDARY
    return tuple(scene.boundary.get(k, BOUNDARY_DEFAULTS[scene.object][k]) for k in BOUNDARY[scene.object])


def _closure(scene, names) -> set:
    """``names`` and every given parameter they are computed from (written expressions, derived formulas)."""
    import re

    from .expr import parse_value
    params = set(scene.parameters)
    todo, seen = [n for n in names if n in params], set()
    while todo:
        k = todo.pop()
        if k in seen:
            continue
        seen.add(k)
        if k in scene.derived:
            todo += [w for w in re.findall(r"[A-Za-z_][A-Za-z_0-9]*", scene.derived[k]) if w in params]
        elif k in scene.given:
            try:
                todo += [w for w in parse_value(k, scene.given[k]).names if w in params]
            except SymgeomError:
                pass
    return seen


def unused_inputs(plan, used=()) -> tuple:
    """Warnings for every value the scene gives that neither the plan's analysis (``used``: the names
    it read) nor the plan's model reads: such a value would have no effect on the run.

    Parameters count as used when the model declares them (required, optional or as an option) or
    when a used value is computed from them; [question] options when the model declares them.
    """
    model = get_model(plan.model)
    sc = plan.scene
    used = set(used)
    consumed = _closure(sc, set(model.consumes) | used)
    notes = dict(model.notes)
    out = []
    for k in sc.parameters:
        if k in sc.derived or k in consumed:
            continue
        out.append(f"{k}: given but not used -- model {model.id} does not read it and the plan's analysis does not "
                   f"depend on it, so it has no effect on this run" + (f" ({notes[k]})" if k in notes else ""))
    for k in sc.options:
        if k == "base_state" or k in sc.parameters or k in model.options or k in used:
            continue
        out.append(f"question.{k}: given but not used by model {model.id} (it reads "
                   f"{', '.join(model.options) or 'no [question] option'}), so it has no effect on this run"
                   + (f" ({notes[k]})" if k in notes else ""))
    return tuple(out)


def admit(plan, used=()) -> tuple:
    """Check at plan time that the plan's model runs this scene; returns the plan's warnings.

    Raises :class:`~symgeom.scenes.scene.SceneError` (naming the key and the supported values) for a
    boundary condition the model does not declare, a missing or non-positive required parameter,
    or whatever the model's own ``check`` refuses (the same setup code its runner uses).  Returns
    the model's warnings and :func:`unused_inputs`.
    """
    model = check_parameters(plan)
    if model.boundaries is not None:
        from .spec import BOUNDARY
        keys = tuple(BOUNDARY[plan.scene.object])
        got = _boundary_values(plan.scene)
        if got not in model.boundaries:
            def fmt(v):
                return "/".join(v)
            raise SceneError(f"boundary: model {model.id} runs {'/'.join(keys)} = "
                             f"{', '.join(fmt(b) for b in model.boundaries)}; got {fmt(got)}"
                             + (f" ({model.boundary_note})" if model.boundary_note else ""))
    warnings = tuple(model.check(plan)) if model.check is not None else ()
    return warnings + unused_inputs(plan, used)
