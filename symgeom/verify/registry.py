"""Registry and runner of machine-checked identities.

An :class:`Identity` is a named check tied to one or more charts.  Its ``check(chart)`` returns
either a list of residual expressions (each must be an exact symbolic zero, proved with
:func:`symgeom.algebra.prove_zero`) or a :class:`Result`-compatible tuple for numerical checks.

Status values:

``proved``
    every residual is an exact symbolic zero;
``passed``
    a numerical check (quadrature, ODE integration) met its stated tolerance -- not a proof;
``failed``
    a residual is nonzero (or the numerical check missed its tolerance);
``unproved``
    the random-rational pre-check finds zero but the exact reduction did not close;
``timeout`` / ``error``
    the check did not finish in its time budget / raised;
``skipped``
    a check marked slow on this chart (``Identity.slow``), not run unless ``include_slow``
    (``symgeom verify --all``).
"""

from __future__ import annotations

import importlib
import signal
import time
from dataclasses import dataclass, field
from typing import Callable, Sequence

__all__ = ["Identity", "Result", "Numeric", "collect", "run", "MODULES"]

# Modules contributing identities, lowest layer first.  A module that does not exist yet is skipped.
MODULES = (
    "symgeom.verify.geometry_identities",
    "symgeom.verify.curve_identities",
    "symgeom.verify.moving_identities",
    "symgeom.verify.membrane_identities",
    "symgeom.verify.rod_identities",
    "symgeom.verify.dimension_identities",
)


@dataclass(frozen=True)
class Numeric:
    """Outcome of a numerical check: ``error`` must be <= ``tol``."""

    error: float
    tol: float
    method: str

    @property
    def ok(self) -> bool:
        return bool(self.error <= self.tol)


@dataclass(frozen=True)
class Identity:
    """A named identity checked on each of ``charts``.

    Parameters
    ----------
    name : str
        Short identifier (``codazzi``, ``gauss-bonnet``, ...).
    label : str
        The review's equation label(s) it checks (``"codazzi"``, ``"dadtb"``).
    charts : tuple of str
        Names of the charts (or other subjects) it runs on.
    check : callable
        ``check(subject_name) -> list of residuals | Numeric``.
    description : str
        One line saying what is checked.
    """

    name: str
    label: str
    charts: tuple
    check: Callable
    description: str = ""
    timeout: float = 60.0
    slow: tuple = ()


@dataclass(frozen=True)
class Result:
    identity: str
    chart: str
    status: str
    method: str
    seconds: float
    detail: str = ""

    def as_dict(self) -> dict:
        return {"identity": self.identity, "chart": self.chart, "status": self.status,
                "method": self.method, "seconds": round(self.seconds, 4), "detail": self.detail}


def collect(modules: Sequence[str] = MODULES) -> list[Identity]:
    """All identities of the registered modules, in order."""
    out = []
    for m in modules:
        try:
            mod = importlib.import_module(m)
        except ModuleNotFoundError as e:
            if e.name == m:
                continue
            raise
        out.extend(mod.IDENTITIES)
    return out


class _Timeout(Exception):
    pass


def _alarm(signum, frame):  # pragma: no cover - signal handler
    raise _Timeout()


def run_one(ident: Identity, chart: str) -> Result:
    """Run one identity on one chart, with its time budget (SIGALRM on the main thread)."""
    from ..algebra import prove_zero

    t0 = time.perf_counter()
    use_alarm = hasattr(signal, "setitimer")
    old = None
    try:
        if use_alarm:
            try:
                old = signal.signal(signal.SIGALRM, _alarm)
                signal.setitimer(signal.ITIMER_REAL, ident.timeout)
            except ValueError:  # not the main thread
                use_alarm = False
        out = ident.check(chart)
        if isinstance(out, Numeric):
            status = "passed" if out.ok else "failed"
            return Result(ident.name, chart, status, out.method, time.perf_counter() - t0,
                          f"error {out.error:.3g} (tol {out.tol:.1g})")
        methods = set()
        for k, res in enumerate(out):
            z = prove_zero(res)
            methods.add(z.method)
            if not z.proved:
                return Result(ident.name, chart, z.status, z.method, time.perf_counter() - t0,
                              f"residual #{k}: {z.detail}")
        method = "; ".join(sorted(methods)) or "exact: no residuals"
        return Result(ident.name, chart, "proved", method, time.perf_counter() - t0)
    except _Timeout:
        return Result(ident.name, chart, "timeout", "exact", time.perf_counter() - t0,
                      f"exceeded {ident.timeout:g} s")
    except Exception as e:  # an identity that raises is reported, never hidden
        return Result(ident.name, chart, "error", "exact", time.perf_counter() - t0, f"{type(e).__name__}: {e}")
    finally:
        if use_alarm:
            signal.setitimer(signal.ITIMER_REAL, 0)
            if old is not None:
                signal.signal(signal.SIGALRM, old)


def run(*, identities: Sequence[str] | None = None, charts: Sequence[str] | None = None,
        modules: Sequence[str] = MODULES, include_slow: bool = False) -> list[Result]:
    """Run the catalogue (optionally filtered by identity and chart names).

    Checks marked slow on a chart are reported as ``skipped`` unless ``include_slow`` or the
    identity was asked for by name.
    """
    results = []
    for ident in collect(modules):
        if identities and ident.name not in identities:
            continue
        for ch in ident.charts:
            if charts and ch not in charts:
                continue
            if ch in ident.slow and not include_slow and not identities:
                results.append(Result(ident.name, ch, "skipped", "slow: run with --all", 0.0,
                                      "marked slow on this chart"))
                continue
            results.append(run_one(ident, ch))
    return results
