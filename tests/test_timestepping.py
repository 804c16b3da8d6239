"""The time-stepping layer (symgeom.numerics.timestepping): orders of convergence of every scheme on a
scalar stiff problem with a closed form, and the bookkeeping every solver shares (non-finite and
blow-up detection, failures keeping the last good state, checkpoints, progress, the registry).

The convergence problem is Prothero & Robinson's stiff test with a nonlinear explicit part,
y' = lambda y + f(t, y), f = phi' - lambda phi + mu (phi^2 - y^2), lambda = -50, whose solution
from y(0) = phi(0) is y = phi(t) = cos t + 2; lambda y is the implicit (SBDF) or exactly integrated
(ETDRK2) part, f is explicit.
"""

import io

import numpy as np
import pytest

from symgeom.errors import DynamicsError, SymgeomError
from symgeom.numerics import timestepping as ts
from symgeom.numerics.timestepping import (CheckpointOptions, ImexStage, Integrator, Scheme, StepperOptions,
                                           StepReport, TextProgress, diagonal_phi_functions, get_scheme,
                                           make_integrator, progress_from_bar, register_scheme, scheme_names,
                                           uniform_steps)

LAMBDA, MU = -50.0, 0.5


def exact(t):
    return np.cos(t) + 2.0


def explicit_part(t, y, lam=LAMBDA):
    return -np.sin(t) - lam * exact(t) + MU * (exact(t) ** 2 - y**2)


class StiffImex:
    """lambda y implicit, f explicit (an ImexSplitting)."""

    def __init__(self, lam=LAMBDA):
        self.lam = lam

    def evaluate(self, state, t, h):
        return ImexStage(state, values=state, explicit=explicit_part(t, state, self.lam))

    def solve_implicit(self, shift, rhs, frozen, t_new, newest):
        return rhs / (shift - self.lam)


class StiffExponential:
    """lambda y integrated exactly, f explicit (an ExponentialSplitting)."""

    def phi_functions(self, h):
        return diagonal_phi_functions(np.array([LAMBDA]), h)

    def nonlinear(self, state, t):
        return explicit_part(t, state)


def final_error(name, dt, lam=LAMBDA, **kw):
    splitting = StiffImex(lam) if name.startswith("sbdf") else StiffExponential()
    n, h = uniform_steps(1.0, dt)
    run = make_integrator(name, splitting, np.array([exact(0.0)]), dt=h, **kw)
    return abs(run.run(n)[0] - exact(1.0))


def measured_orders(name, lam=LAMBDA, **kw):
    dts = [1 / 40, 1 / 80, 1 / 160, 1 / 320]
    e = np.array([final_error(name, dt, lam, **kw) for dt in dts])
    return np.log2(e[:-1] / e[1:])


@pytest.mark.parametrize("name,order", [("sbdf1", 1), ("sbdf2", 2), ("sbdf3", 3), ("etdrk2", 2)])
def test_order_of_convergence_on_the_stiff_scalar_problem(name, order):
    rates = measured_orders(name)
    # measured (dt = 1/40 .. 1/320): sbdf1 0.99 1.00 1.00, sbdf2 2.03 2.01 2.01, sbdf3 2.98 2.99 3.00,
    # etdrk2 1.89 1.94 1.97 (ETDRK2 reaches its order from below as lambda dt shrinks)
    assert np.all(np.abs(rates - order) < 0.12), rates
    assert get_scheme(name).order == order


def test_sbdf3_needs_its_substepped_start():
    """Without the sub-stepped first interval SBDF3's first (first-order) step costs it an order once
    the start-up error is not damped away (lambda = -1; at lambda = -50 it decays like e^{-50 t}):
    measured 1.58 1.82 1.92 with one substep, 2.99 3.02 3.05 with the default 16."""
    assert np.all(np.abs(measured_orders("sbdf3", lam=-1.0) - 3) < 0.1)
    rates = measured_orders("sbdf3", lam=-1.0, options=StepperOptions(start_substeps=1))
    assert np.all(rates < 2.0) and rates[-1] > 1.8, rates


@pytest.mark.parametrize("name", ["sbdf1", "sbdf2", "sbdf3"])
def test_stiff_part_sets_no_step_limit(name):
    """lambda = -1e6 at dt = 0.05 (|lambda dt| = 5e4): stable, the error stays O(dt^p) (measured
    4.1e-2, 1.5e-3, 1.0e-4 for p = 1, 2, 3; the explicit part carries -lambda phi, whose
    extrapolation error the implicit solve divides by |lambda| again)."""
    p = get_scheme(name).order
    n, h = uniform_steps(1.0, 0.05)
    run = make_integrator(name, StiffImex(lam=-1e6), np.array([exact(0.0)]), dt=h)
    assert abs(run.run(n)[0] - exact(1.0)) < 2 * h**p
    # the same step taken explicitly (forward Euler on lambda y) blows up: the test is not vacuous
    with pytest.raises(DynamicsError, match="non-finite"):
        Explicit(np.array([exact(0.0)]), dt=h, options=StepperOptions(label="explicit")).run(n)


class Explicit(Integrator):
    """A solver-supplied _step_impl: forward Euler on y' = lambda y + f with lambda = -1e6."""

    def _step_impl(self, state, t, t_new):
        with np.errstate(over="ignore", invalid="ignore"):
            return state + self.dt * (-1e6 * state + explicit_part(t, state, -1e6))


def test_bookkeeping_time_is_t0_plus_k_dt():
    run = make_integrator("sbdf2", StiffImex(), np.array([exact(0.3)]), dt=0.1, t0=0.3)
    for _ in range(7):
        run.step()
    assert run.steps_done == 7 and run.t == 0.3 + 7 * 0.1


class Faulty(StiffImex):
    """Returns NaN (or raises) from the implicit solve at a given time."""

    def __init__(self, bad_after, how="nan"):
        super().__init__()
        self.bad_after, self.how = bad_after, how

    def solve_implicit(self, shift, rhs, frozen, t_new, newest):
        if t_new > self.bad_after:
            if self.how == "raise":
                raise np.linalg.LinAlgError("Singular matrix")
            return np.array([np.nan])
        return super().solve_implicit(shift, rhs, frozen, t_new, newest)


def test_non_finite_state_raises_naming_time_and_step_and_keeps_the_last_good_state():
    run = make_integrator("sbdf1", Faulty(0.25), np.array([exact(0.0)]), dt=0.1,
                          options=StepperOptions(label="the test run"))
    with pytest.raises(DynamicsError) as info:
        run.run(10)
    msg = str(info.value)
    assert msg.startswith("the test run: non-finite new state (1 of 1 values non-finite) at t = 0.3 (step 3)")
    assert "last good state at t = 0.2 kept in err.state" in msg
    err = info.value
    assert err.step == 2 and err.t == pytest.approx(0.2) and np.isfinite(err.state).all()
    assert run.steps_done == 2 and run.state is err.state           # the integrator stays at the good state


def test_failed_step_and_solver_check_and_failure_hooks():
    run = make_integrator("sbdf2", Faulty(0.15, how="raise"), np.array([exact(0.0)]), dt=0.1)
    with pytest.raises(DynamicsError, match=r"step failed \(Singular matrix\) at t = 0.2 \(step 2\)"):
        run.run(5)
    written = []
    run = make_integrator("sbdf2", StiffImex(), np.array([exact(0.0)]), dt=0.1,
                          check=lambda y: "left the band" if y[0] < 2.9 else None,
                          failure_state=lambda snap: ("view", snap.t),
                          on_failure=lambda snap, msg: written.append((snap.step, msg)) or "written to disk")
    with pytest.raises(DynamicsError, match="left the band at t = ") as info:
        run.run(20)
    assert info.value.state == ("view", info.value.t) and str(info.value).endswith("written to disk")
    assert written and written[0][0] == info.value.step and exact(info.value.t) >= 2.9
    with pytest.raises(DynamicsError, match="initial state is not finite"):
        make_integrator("sbdf1", StiffImex(), np.array([np.inf]), dt=0.1)
    with pytest.raises(DynamicsError, match="dt > 0"):
        make_integrator("sbdf1", StiffImex(), np.array([1.0]), dt=0.0)


def test_checkpoints_every_k_steps_at_requested_times_and_at_the_end():
    written = []
    cps = (CheckpointOptions(every=3),
           CheckpointOptions(times=(0.45, 0.25, 0.5, 5.0), final=True, write=written.append))
    run = make_integrator("sbdf2", StiffImex(), np.array([exact(0.0)]), dt=0.1, options=StepperOptions(checkpoints=cps))
    run.run(10)
    plain = make_integrator("sbdf2", StiffImex(), np.array([exact(0.0)]), dt=0.1)
    after = {k: plain.step() for k in range(1, 11)}
    assert [s.step for s in run.snapshots] == [3, 6, 9]
    assert [s.step for s in written] == [3, 5, 10]                  # t = 0.3 >= 0.25, 0.5 (both 0.45 and 0.5), the end
    assert [s.t for s in written] == [0.1 * 3, 0.1 * 5, 0.1 * 10]
    for s in run.snapshots + written:                                # each is the state after its step
        assert np.array_equal(s.state, after[s.step])
    assert CheckpointOptions(times=(2.0, 1.0)).times == (1.0, 2.0)
    with pytest.raises(SymgeomError, match="every"):
        CheckpointOptions(every=0)
    with pytest.raises(SymgeomError, match="CheckpointOptions"):
        StepperOptions(checkpoints=({"every": 2},))


def test_progress_callbacks():
    buf = io.StringIO()
    run = make_integrator("sbdf1", StiffImex(), np.array([exact(0.0)]), dt=0.01, progress=TextProgress(stream=buf))
    run.run(100)
    frames = buf.getvalue().split("\r")[1:]
    assert len(frames) == 50 and frames[-1] == f"[{'#' * 40}] 100.0%  t = 1\n"
    from symgeom.scenes.progress import Progress
    out = io.StringIO()
    with Progress(4, "scene", stream=out, interval=0.0) as bar:
        run = make_integrator("etdrk2", StiffExponential(), np.array([exact(0.0)]), dt=0.25,
                              progress=progress_from_bar(bar))
        run.run(4)
    assert out.getvalue().rstrip().endswith("100%  4/4  t = 1")
    reports = []
    make_integrator("sbdf3", StiffImex(), np.array([exact(0.0)]), dt=0.5, progress=reports.append).run(2)
    assert reports == [StepReport(1, 2, 0.5, 1.0), StepReport(2, 2, 1.0, 1.0)]


def test_registry(monkeypatch):
    assert scheme_names() == ("etdrk2", "sbdf1", "sbdf2", "sbdf3")
    assert [get_scheme(f"sbdf{k}").start_substeps for k in (1, 2, 3)] == [1, 4, 16]
    with pytest.raises(SymgeomError, match="unknown time-stepping scheme 'rk4'; registered: etdrk2, sbdf1"):
        get_scheme("rk4")
    with pytest.raises(SymgeomError, match="registered already"):
        register_scheme(get_scheme("sbdf2"))
    with pytest.raises(SymgeomError, match="runs SBDF1-3"):
        ts.SbdfIntegrator(StiffImex(), np.array([1.0]), scheme=get_scheme("etdrk2"), dt=0.1)
    with pytest.raises(SymgeomError, match="Integrator subclass"):
        Scheme("x", "exponential", 1, dict)
    # a scheme registered by name with its own _step_impl gets the same bookkeeping
    monkeypatch.setattr(ts, "_SCHEMES", dict(ts._SCHEMES))

    class ForwardEuler(Integrator):
        def __init__(self, splitting, state, **kw):
            super().__init__(state, **kw)
            self.splitting = splitting

        def _step_impl(self, state, t, t_new):
            return state + self.dt * self.splitting(t, state)

    register_scheme(Scheme("euler", "exponential", 1, ForwardEuler))
    run = make_integrator("euler", lambda t, y: -y, np.array([1.0]), dt=1e-3)
    assert abs(run.run(1000)[0] - np.exp(-1.0)) < 2e-4 and run.scheme.name == "euler" and run.t == 1.0


def test_uniform_steps_and_phi_functions():
    assert uniform_steps(1.0, 0.3) == (4, 0.25) and uniform_steps(0.0, 0.1) == (0, 0.1)
    assert uniform_steps(0.0, 0.1, at_least_one=True) == (1, 0.0)
    with pytest.raises(DynamicsError, match="dt > 0"):
        uniform_steps(1.0, -0.1)
    z = np.array([-1e-6, -1e-5, -2e-4, -1.0, -30.0])
    f = diagonal_phi_functions(z, 1.0)
    assert np.allclose(f.exp, np.exp(z), rtol=1e-15, atol=0)
    assert np.allclose(f.phi1, np.expm1(z) / z, rtol=1e-12, atol=0)
    # phi_2 against (e^z - 1 - z)/z^2 in 40-digit arithmetic
    import mpmath
    with mpmath.workdps(40):
        ref = np.array([float((mpmath.exp(mpmath.mpf(x)) - 1 - mpmath.mpf(x)) / mpmath.mpf(x) ** 2) for x in z])
    assert np.allclose(f.phi2, ref, rtol=1e-11, atol=0)
