"""Nonlinear resistive-force-theory dynamics of an inextensible, twistable rod (Sec. III E).

The right-hand sides are the generated module ``generated/filament_rft.py``, emitted by
``symgeom generate`` from :func:`symgeom.mechanics.rod_motion.rft_equations` (the derived forms of
eqs. F, reqn, LambdaEqn, tanmbal and twisteqn -- nothing here is typed in from the review):

* centerline velocity  d_t r = f_par/zeta_par + f_perp/zeta_perp, f = F'            (eq. reqn)
* tension: the explicit second-order ODE  Lambda'' + a1 Lambda' + a0 Lambda = rhs     (eq. LambdaEqn)
  solved as a boundary-value problem at every step;
* twist:  d_t Omega_3 = C Omega_3''/zeta_r + r' x r'' . (d_t r)'                       (eq. twisteqn)

Discretisation: Chebyshev points on [0, L], the centerline represented as r = cubic + Q^4 u with
u = r'''' (Q the spectral integration matrix).  Time stepping: semi-implicit BDF of order 1-3
(SBDF2 by default, SBDF3 with a sub-stepped start).  Implicit, with frozen extrapolated
coefficients taken from the generated velocity (which is linear in each of them):

* the bending term -A M(r') r'''' (M the RFT mobility),
* the twist-bend force C (Omega_3 r' x r'')' -- in r'' and r''' at frozen twist and, with the twist
  equation on, in Omega_3 at frozen shape, solved together with the twist equation (its diffusion
  and its feedback r' x r'' . d_s(velocity)); this keeps large-amplitude twirling stable,
* the tension: the tension of eq. LambdaEqn (computed from the current state) plus an increment
  dLambda determined, together with the new shape, by |r'_new| = 1 at the interior points
  (Newton-iterated to rounding; Tornberg & Shelley 2004 use the linearised form) with
  dLambda = 0 at a free end.  A free or hinged end point is corrected afterwards by the minimum-
  norm projection :meth:`Filament.project`.  ``solve(..., implicit_tension=False)`` gives the
  explicit-tension scheme with the penalty r'.(d_t r)' = beta (1 - |r'|^2)/2
  (``FilamentParams.penalty`` = beta dt), which lets |r'| drift by ~1e-2 in fast transients.

Explicit stepping would need dt <~ ds^4 zeta_perp/(8A).  ``Filament(..., twist=False)`` skips
the twist equation (Omega_3 frozen at its initial profile); that is exact to linear order for a
straight rod carrying the steady motor profile of eq. ExTwistProfile, because the feedback
r' x r'' . (d_t r)' is quadratic in the deflection.

Boundary conditions (:class:`End`): ``free`` (r'' = r''' = 0, Lambda = 0, Omega_3 = 0),
``clamped`` (r and r' prescribed, r'.v = r'.(prescribed velocity) for the tension, Omega_3' =
zeta_r omega/C with ``omega`` the motor rate), ``hinged`` (r prescribed, r'' = 0, Omega_3 = 0).
A clamped or hinged end may slide along an axis a (``End(..., slide=a)``): the position across a
is prescribed, the position along a is free, and no axial force acts, F . a = 0 (the tension
condition Lambda = (A a.r''' - C Omega_3 (r' x r'').a)/(t.a)); its sixth boundary row is the
unit-speed identity d.r'' = 0 (clamped, r' = d) or t.r''' = -|r''|^2 = 0 (hinged, at the
extrapolated tangent).  Two pinned ends a fixed distance apart cannot relax a bent rod to the
straight one (the bent shape is shorter end to end than L): it stays in the Euler-buckled
equilibrium, tension -A (pi/L)^2 for hinged ends, and for a nearly straight rod the tension is
nearly undetermined (exactly so for the straight rod, where a constant Lambda moves nothing).
A prescribed end motion ``position(t)`` drives the end (the driven-filament problem).  A
background flow ``flow(x) -> u`` (e.g. :class:`~symgeom.dynamics.flows.LinearFlow`, u = U + G.x)
enters through the velocity relative to the fluid, the tension equation (r'.(d_t r)' = 0 for the
total velocity) and the rotational drag (omega_3 relative to the fluid spin (curl u).r'/2).

Examples
--------
>>> p = FilamentParams(A=1.0, C=1.0, zeta_perp=1.0, zeta_par=0.5, zeta_r=1.0, L=1.0, n=16)
>>> rod = Filament(p, base=End("clamped"), tip=End("free"))
>>> rod.s.shape
(16,)
"""

from __future__ import annotations

import io
import os
import sys
from dataclasses import asdict, dataclass, replace
from functools import cached_property
from typing import Callable

import numpy as np

from ..errors import DynamicsError, SymgeomError
from .flows import LinearFlow, flow_at, flow_gradient_at
from .rodgrid import (_cheb, _fact, _integration, beam_eigenvalue, beam_mode, clenshaw_curtis, graph_state,
                      linear_beam_mode, planar_from_angle, straight_state)

__all__ = ["FilamentParams", "End", "Filament", "FilamentResult", "LinearFlow", "straight_state", "beam_mode",
           "linear_beam_mode", "beam_eigenvalue", "graph_state", "planar_from_angle", "clenshaw_curtis"]

_JET_NAMES = [f"{c}_{'s' * k}" for c in "xyz" for k in range(1, 6)]
# SBDF(k): (a0 x^{n+1} + sum_j a_j x^{n-j})/dt = L x^{n+1} + sum_j b_j N^{n-j}
_SBDF = {1: (1.0, (-1.0,)), 2: (1.5, (-2.0, 0.5)), 3: (11.0 / 6.0, (-3.0, 1.5, -1.0 / 3.0))}
_EXTRAP = {1: (1.0,), 2: (2.0, -1.0), 3: (3.0, -3.0, 1.0)}


@dataclass(frozen=True)
class FilamentParams:
    """Moduli, drag coefficients and discretisation of the rod.

    A, C : bend and twist moduli (energy x length); zeta_perp, zeta_par : RFT drag per length;
    zeta_r : rotational drag; L : length; n : Chebyshev points; penalty : beta dt of the
    inextensibility correction (0 disables it).
    """

    A: float
    C: float
    zeta_perp: float
    zeta_par: float
    zeta_r: float
    L: float = 1.0
    n: int = 24
    penalty: float = 1.0

    def __post_init__(self):
        for name in ("A", "zeta_perp", "zeta_par", "zeta_r", "L"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise SymgeomError(f"FilamentParams.{name} must be positive and finite, got {v!r}")
        if not (np.isfinite(self.C) and self.C >= 0):
            raise SymgeomError(f"FilamentParams.C must be >= 0, got {self.C!r}")
        if int(self.n) != self.n or self.n < 8:
            raise SymgeomError(f"FilamentParams.n must be an integer >= 8, got {self.n!r}")


@dataclass(frozen=True)
class End:
    """Boundary condition at one end: ``kind`` in free / clamped / hinged.

    position, direction : fixed position and tangent of a clamped (position only: hinged) end,
    taken from the initial state when None; omega : motor rate driving Omega_3 at a clamped end;
    motion : optional ``t -> position`` prescribing the end's motion (``velocity`` its derivative);
    slide : optional axis (3-vector) along which a clamped or hinged end slides freely: its position
    across the axis stays fixed, its position along the axis is free and no axial force acts there
    (F . axis = 0, F = -A r''' + C Omega_3 r' x r'' + Lambda r').  An inextensible rod pinned at
    both ends a fixed distance apart cannot straighten (a bent shape's end-to-end distance is
    shorter than its length), so a relaxation with two pinned ends needs one of them sliding.
    """

    kind: str = "free"
    position: tuple | None = None
    direction: tuple | None = None
    omega: float = 0.0
    motion: Callable | None = None
    velocity: Callable | None = None
    slide: tuple | None = None

    def __post_init__(self):
        if self.kind not in ("free", "clamped", "hinged"):
            raise SymgeomError(f"End.kind must be free, clamped or hinged, got {self.kind!r}")
        if self.motion is not None and self.velocity is None:
            raise SymgeomError("End.motion needs End.velocity (its time derivative) for the tension condition")
        if self.kind == "free" and (self.motion is not None or self.omega):
            raise SymgeomError("a free end cannot have a prescribed motion or a motor")
        if self.slide is not None:
            a = np.asarray(self.slide, dtype=float)
            if self.kind == "free":
                raise SymgeomError("End.slide: a free end moves freely already; slide is for a clamped or hinged end")
            if self.motion is not None:
                raise SymgeomError("End.slide: a sliding end cannot also have a prescribed motion")
            if a.shape != (3,) or not np.all(np.isfinite(a)) or not np.linalg.norm(a) > 0:
                raise SymgeomError(f"End.slide must be a nonzero finite 3-vector (the sliding axis), got {self.slide!r}")
            object.__setattr__(self, "slide", tuple(float(x) for x in a / np.linalg.norm(a)))


def _across(axis) -> tuple:
    """Two unit vectors orthogonal to the unit vector ``axis`` and to each other."""
    a = np.asarray(axis, dtype=float)
    e1 = np.cross(a, np.eye(3)[int(np.argmin(np.abs(a)))])
    e1 /= np.linalg.norm(e1)
    return e1, np.cross(a, e1)


@dataclass(frozen=True)
class FilamentResult:
    """solve_ivp-style result: ``t``, ``y`` (packed states, one column per saved time), plus
    ``r`` (nt, 3, n), ``Omega3`` (nt, n), ``length_drift`` (max | |r'| - 1 | over the points per
    saved time) and ``length_change`` (relative change of the length int |r'| ds per saved time)."""

    t: np.ndarray
    r: np.ndarray
    Omega3: np.ndarray
    length_drift: np.ndarray
    s: np.ndarray
    params: FilamentParams
    nsteps: int
    success: bool = True
    message: str = "ok"
    length_change: np.ndarray | None = None

    @property
    def y(self):
        return np.concatenate([self.r.reshape(len(self.t), -1), self.Omega3], axis=1).T

    def save(self, path: str) -> tuple[str, str]:
        """Write ``path.npz`` (arrays) and ``path.json`` (parameters, provenance) atomically."""
        from .._version import __version__
        from ..atomic import write_bytes, write_json
        base = os.fspath(path)
        buf = io.BytesIO()
        extra = {} if self.length_change is None else {"length_change": self.length_change}
        np.savez(buf, t=self.t, r=self.r, Omega3=self.Omega3, s=self.s, length_drift=self.length_drift, **extra)
        write_bytes(base + ".npz", buf.getvalue(), parents=False)
        meta = {"params": asdict(self.params), "nsteps": self.nsteps, "success": self.success,
                "message": self.message, "symgeom": __version__}
        write_json(base + ".json", meta)
        return base + ".npz", base + ".json"


def _kernel():
    from ..codegen import load
    return load("filament_rft")



class Filament:
    """An RFT filament on Chebyshev points (see the module docstring).

    Parameters
    ----------
    params : FilamentParams
    base, tip : End
        Boundary conditions at s = 0 and s = L.
    flow : callable, optional
        Background flow ``flow(x) -> u`` (e.g. :class:`~symgeom.dynamics.flows.LinearFlow`).
    twist : bool
        True (default): evolve Omega_3 by eq. twisteqn.  False: skip the twist equation and keep
        Omega_3 at its initial profile (zero when ``Omega0`` is None) -- exact whenever the twist
        stays at that profile, in particular for small deflections of a straight rod whose twist is
        the steady motor profile (the shape feedback r' x r'' . (d_t r)' is quadratic in the
        deflection, so twist decouples from shape at linear order).
    kernel : module-like, optional
        The generated RFT kernel (functions ``velocity``, ``tension_coefficients``, ``twist_rate``,
        ... as in ``generated/filament_rft.py``); default ``symgeom.codegen.load("filament_rft")``.
        A scene plan passes a cached, reduced kernel here (e.g. the bend-only one).
    """

    def __init__(self, params: FilamentParams, *, base: End = End("clamped"), tip: End = End("free"),
                 flow: Callable | None = None, twist: bool = True, kernel=None):
        self.params = params
        self._ends0 = (base, tip)       # as given; solve() resolves positions from each initial state
        self.base, self.tip = base, tip
        self.flow = flow
        self.twist = bool(twist)
        n = params.n
        self.s, D1 = _cheb(n, params.L)
        self.D = [np.eye(n), D1]
        for _ in range(4):
            self.D.append(self.D[-1] @ D1)
        Q = _integration(n, params.L)
        self.Q = [np.eye(n), Q, Q @ Q, Q @ Q @ Q, Q @ Q @ Q @ Q]
        sv = self.s
        # r = c0 + c1 s + c2 s^2/2 + c3 s^3/6 + Q^4 u,  u = r^(4) (integral formulation)
        self._P = [np.stack([sv**k / _fact(k) for k in range(4)], axis=1)]
        for m in range(1, 5):
            self._P.append(np.stack([(sv ** (k - m) / _fact(k - m) if k >= m else 0 * sv) for k in range(4)], axis=1))
        # R[k]: (c, u) of one component -> its k-th derivative at the points (n x (n + 4))
        self._R = [np.concatenate([self._P[k], self.Q[4 - k]], axis=1) for k in range(5)]
        self._k = _kernel() if kernel is None else kernel
        self._pars = dict(A=params.A, C=params.C, zeta_perp=params.zeta_perp, zeta_par=params.zeta_par)

    # ------------------------------------------------------------------ pieces
    def represent(self, r: np.ndarray):
        """(cubic coefficients (3, 4), u = r^(4) (3, n)) of a state given by its values.

        The values fix r at the points but not the derivatives of the representation; these are
        fitted (least squares, scaled by (L/n^2)^k) to the derivatives r', r'', r''' of the
        polynomial interpolant, so that unit-speed values give a unit-speed representation."""
        p = self.params
        h = p.L / p.n**2
        M = np.concatenate([self._R[k] * h**k for k in range(4)], axis=0)
        rhs = np.concatenate([(self.D[k] @ r.T) * h**k for k in range(4)], axis=0)
        sol = np.linalg.lstsq(M, rhs, rcond=None)[0]
        return sol[:4].T.copy(), sol[4:].T.copy()

    def values(self, rep) -> np.ndarray:
        c, u = rep
        return np.concatenate([c, u], axis=1) @ self._R[0].T

    def jets_rep(self, rep) -> dict:
        """Jets r' .. r^(5) from the integral representation (only r^(5) uses a derivative)."""
        c, u = rep
        cu = np.concatenate([c, u], axis=1)
        out = {}
        for k in range(1, 5):
            d = cu @ self._R[k].T
            for i, comp in enumerate("xyz"):
                out[f"{comp}_{'s' * k}"] = d[i]
        d5 = u @ self.D[1].T
        for i, comp in enumerate("xyz"):
            out[f"{comp}_sssss"] = d5[i]
        return out

    def jets(self, r) -> dict:
        """Jets of a state given as values (3, n) or as a representation (c, u)."""
        if isinstance(r, tuple):
            return self.jets_rep(r)
        out = {}
        for c, comp in enumerate("xyz"):
            for k in range(1, 6):
                out[f"{comp}_{'s' * k}"] = self.D[k] @ r[c]
        return out

    def _velocity(self, J, Om, Oms, Lam, Lams):
        v = self._k.velocity(**{k: J[k] for k in _JET_NAMES if not k.endswith("sssss")},
                             Omega3=Om, Omega3_s=Oms, Lambda=Lam, Lambda_s=Lams, **self._pars)
        return np.array(v)

    def _split(self, J, Om, Oms, implicit_twist: bool, coupled: bool = False):
        """One batched evaluation of the generated velocity, which is linear in (Lambda, Lambda')
        and in r'''' and, through the twist force C (Omega_3 r' x r'')', in (r'', r''') at fixed
        (r', Omega_3) and in (Omega_3, Omega_3') at fixed r:

        returns v_0 (tension-free velocity of the state), b_L, b_Ls (d v/d Lambda, d v/d Lambda'),
        B = d v/d r'''' (3, 3, n), the twist-coupling matrices E3 = d v_twist/d r''',
        E2 = d v_twist/d r'' (3, 3, n; zero unless ``implicit_twist``) and, with ``coupled``,
        g0 = d v_twist/d Omega_3, g1 = d v_twist/d Omega_3' (3, n; else None)."""
        n = self.params.n
        K = 16 if coupled else (13 if implicit_twist else 6)
        args = {k: np.repeat(J[k][None, :], K, axis=0) for k in _JET_NAMES if not k.endswith("sssss")}
        Lam = np.zeros((K, n))
        Lams = np.zeros((K, n))
        Lam[1] = 1.0
        Lams[2] = 1.0
        for j, c in enumerate("xyz"):
            args[f"{c}_ssss"][3 + j] += 1.0
        Acol = np.full((K, 1), self.params.A)
        OmK = np.repeat(Om[None, :], K, axis=0)
        OmsK = np.repeat(Oms[None, :], K, axis=0)
        if K > 6:
            Acol[6:] = 0.0
            for c in "xyz":                      # cases 6..12: the pure twist force (A = 0, Lambda = 0)
                for o in ("ss", "sss", "ssss"):
                    args[f"{c}_{o}"][6:13] = 0.0
                args[f"{c}_ssss"][13:] = 0.0
            for j, c in enumerate("xyz"):
                args[f"{c}_sss"][6 + j] = 1.0
                args[f"{c}_ss"][9 + j] = 1.0
        if coupled:                              # cases 13..15: unit Omega_3, unit Omega_3', none
            OmK[13:] = 0.0
            OmsK[13:] = 0.0
            OmK[13] = 1.0
            OmsK[14] = 1.0
        pars = dict(self._pars, A=Acol)
        V = np.array(self._k.velocity(**args, Omega3=OmK, Omega3_s=OmsK, Lambda=Lam,
                                      Lambda_s=Lams, **{k: v for k, v in pars.items()}))   # (3, K, n)
        v0 = V[:, 0]
        bL, bLs = V[:, 1] - v0, V[:, 2] - v0
        B = np.stack([V[:, 3 + j] - v0 for j in range(3)], axis=1)
        if implicit_twist:
            E3 = np.stack([V[:, 6 + j] - V[:, 12] for j in range(3)], axis=1)
            E2 = np.stack([V[:, 9 + j] - V[:, 12] for j in range(3)], axis=1)
        else:
            E3 = E2 = np.zeros((3, 3, n))
        g0 = g1 = None
        if coupled:
            g0, g1 = V[:, 13] - V[:, 15], V[:, 14] - V[:, 15]
        return v0, bL, bLs, B, E3, E2, g0, g1

    def _tension_solve(self, J, Om, rv, v0, bL, bLs, t, dt, ustretch):
        p = self.params
        co = self._k.tension_coefficients(**{k: J[k] for k in _JET_NAMES if not k.endswith("sssss")},
                                          Omega3=Om, **self._pars)
        a2, a1, a0, rhs = (np.asarray(c) * np.ones(p.n) for c in co)
        tt = np.array([J["x_s"], J["y_s"], J["z_s"]])
        if dt and p.penalty:
            rhs = rhs + p.zeta_par * (p.penalty / dt) * (1.0 - np.sum(tt * tt, axis=0)) / 2
        if ustretch is not None:
            # the constraint is r'.(d_t r)' = 0 for the total velocity: zeta_par r'.v_el' = -zeta_par r'.u'
            rhs = rhs - p.zeta_par * ustretch / a2
        M = a2[:, None] * self.D[2] + a1[:, None] * self.D[1] + a0[:, None] * self.D[0]
        b = rhs.copy()
        for end, i in ((self.base, 0), (self.tip, p.n - 1)):
            if end.kind == "free" or end.slide is not None:
                M[i] = 0.0
                M[i, i], b[i] = 1.0, (0.0 if end.slide is None else self._slide_tension(end, i, J, Om)[0])
                continue
            # the end moves with its prescribed velocity: r'.v = r'.V_end, v linear in (Lambda, Lambda')
            ti = tt[:, i]
            Vend = np.zeros(3) if end.velocity is None else np.asarray(end.velocity(t), dtype=float)
            if self.flow is not None:
                Vend = Vend - flow_at(self.flow, rv[:, i:i + 1])[:, 0]
            M[i] = (ti @ bL[:, i]) * self.D[0][i] + (ti @ bLs[:, i]) * self.D[1][i]
            b[i] = ti @ (Vend - v0[:, i])
        return np.linalg.solve(M, b)

    def _slide_tension(self, end, i, J, Om):
        """(Lambda, A/(t.a)) at a sliding end i from no axial force, F . a = 0 with
        F = -A r''' + C Omega_3 r' x r'' + Lambda r': Lambda = (A a.r''' - C Omega_3 (r' x r'').a)/(t.a)."""
        p = self.params
        a = np.asarray(end.slide)
        t = np.array([J["x_s"][i], J["y_s"][i], J["z_s"][i]])
        r2 = np.array([J["x_ss"][i], J["y_ss"][i], J["z_ss"][i]])
        r3 = np.array([J["x_sss"][i], J["y_sss"][i], J["z_sss"][i]])
        ta = float(t @ a)
        if abs(ta) < 1e-3:
            raise DynamicsError(f"the sliding end at s = {self.s[i]:.3g} has turned across its axis (t.a = {ta:.2g})")
        return (p.A * float(a @ r3) - p.C * Om[i] * float(np.cross(t, r2) @ a)) / ta, p.A / ta

    def _flow_terms(self, rv, J):
        """(u on the grid, r'.d_s u, d_s[(curl u).r'/2] + (r' x r'').d_s u) of the background flow."""
        if self.flow is None:
            return None, None, None
        u = flow_at(self.flow, rv)
        us = u @ self.D[1].T
        tt = np.array([J["x_s"], J["y_s"], J["z_s"]])
        kk = np.array([J["x_ss"], J["y_ss"], J["z_ss"]])
        stretch = np.sum(tt * us, axis=0)
        if not self.twist:
            return u, stretch, None
        Gr = flow_gradient_at(self.flow, rv)
        curl = np.stack([Gr[:, 2, 1] - Gr[:, 1, 2], Gr[:, 0, 2] - Gr[:, 2, 0], Gr[:, 1, 0] - Gr[:, 0, 1]])
        spin = 0.5 * np.sum(curl * tt, axis=0)
        tw = self.D[1] @ spin + np.sum(np.cross(tt.T, kk.T).T * us, axis=0)
        return u, stretch, tw

    def _stage(self, rep, Om, t, dt):
        """Everything explicit at one state: (N_r, N_Omega, ops, Lambda, velocity).

        d_t r = N_r + B r'''' + E3 r''' + E2 r'' [+ g0 Omega_3 + g1 Omega_3'] and
        d_t Omega_3 = N_Omega + (C/zeta_r) Omega_3'' [+ k . d_s(B r'''' + g0 Omega_3 + g1 Omega_3')],
        k = r' x r'', where the displayed terms are taken implicitly (frozen, extrapolated
        coefficients ops = (B, E3, E2, b_L, b_Ls, g0, g1, k, sliding-end tension offsets)); the bracketed ones couple shape and
        twist in one implicit solve (``twist=True``, C > 0), which keeps the shape-twist feedback
        stable at large amplitude."""
        p = self.params
        n = p.n
        if not isinstance(rep, tuple):          # values: use the solver's representation of them
            rep = self.represent(np.asarray(rep, dtype=float))
        J = self.jets_rep(rep)
        rv = self.values(rep)
        D1 = self.D[1]
        Oms = D1 @ Om
        coupled = self.twist and p.C > 0
        v0, bL, bLs, B, E3, E2, g0, g1 = self._split(J, Om, Oms, implicit_twist=p.C > 0 and bool(np.any(Om)),
                                                     coupled=coupled)
        u, ustretch, utw = self._flow_terms(rv, J)
        Lam = self._tension_solve(J, Om, rv, v0, bL, bLs, t, dt, ustretch)
        v = v0 + bL * Lam + bLs * (D1 @ Lam)
        if u is not None:
            v = v + u
        j4 = np.array([J["x_ssss"], J["y_ssss"], J["z_ssss"]])
        j3 = np.array([J["x_sss"], J["y_sss"], J["z_sss"]])
        j2 = np.array([J["x_ss"], J["y_ss"], J["z_ss"]])
        Bu = np.einsum("ikn,kn->in", B, j4)
        Nr = v - Bu - np.einsum("ikn,kn->in", E3, j3) - np.einsum("ikn,kn->in", E2, j2)
        Nt = None
        kb = np.zeros((3, n))
        if coupled:
            tt = np.array([J["x_s"], J["y_s"], J["z_s"]])
            kb = np.cross(tt.T, j2.T).T
            gO = g0 * Om + g1 * Oms
            Nr = Nr - gO
        else:
            g0 = g1 = np.zeros((3, n))
        if self.twist:
            Nt = self._twist_rate(J, Om, Lam) - (p.C / p.zeta_r) * (self.D[2] @ Om)
            if coupled:
                Nt = Nt - np.sum(kb * ((Bu + gO) @ D1.T), axis=0)
            if utw is not None:
                Nt = Nt + utw
        # at a sliding end the new tension is Lambda + (A/t.a) a.(r'''_new - r'''): its explicit part
        slide = np.zeros(n)
        for end, i in ((self.base, 0), (self.tip, n - 1)):
            if end.slide is not None:
                slide[i] = self._slide_tension(end, i, J, Om)[1] * float(np.asarray(end.slide) @ j3[:, i])
        return Nr, Nt, (B, E3, E2, bL, bLs, g0, g1, kb, slide), Lam, v

    def _twist_rate(self, J, Om, Lam):
        p = self.params
        return np.asarray(self._k.twist_rate(**J, Omega3=Om, Omega3_s=self.D[1] @ Om, Omega3_ss=self.D[2] @ Om,
                                             Lambda=Lam, A=p.A, C=p.C, zeta_perp=p.zeta_perp,
                                             zeta_r=p.zeta_r)) * np.ones(p.n)

    def tension(self, r, Om: np.ndarray, t: float = 0.0, dt: float | None = None) -> np.ndarray:
        """Solve the tension boundary-value problem for the current state.

        With ``dt`` the inextensibility penalty zeta_par (penalty/dt)(1 - |r'|^2)/2 is added."""
        return self._stage(r, np.asarray(Om, dtype=float), t, dt)[3]

    def velocity(self, r, Om: np.ndarray, t: float = 0.0, dt: float | None = None):
        """(d_t r, Lambda) for the current state (generated velocity with the solved tension, plus
        the background flow)."""
        _, _, _, Lam, v = self._stage(r, np.asarray(Om, dtype=float), t, dt)
        return v, Lam

    def twist_rate(self, r, Om: np.ndarray, Lam: np.ndarray) -> np.ndarray:
        """d_t Omega_3 of eq. twisteqn (quiescent fluid) for the state and tension."""
        return self._twist_rate(self.jets(r), Om, Lam)

    def fun(self, t: float, y: np.ndarray) -> np.ndarray:
        """scipy-compatible right-hand side dy/dt for y = (x, y, z, Omega3) packed on the grid
        (d Omega3/dt = 0 when ``twist=False``)."""
        n = self.params.n
        r, Om = y[:3 * n].reshape(3, n), y[3 * n:]
        _, _, _, Lam, v = self._stage(r, Om, t, None)
        tw = np.zeros(n)
        if self.twist:
            J = self.jets(self.represent(r))
            tw = self._twist_rate(J, Om, Lam)
            utw = self._flow_terms(r, J)[2]
            if utw is not None:
                tw = tw + utw
        return np.concatenate([v.ravel(), tw])

    def energy(self, r: np.ndarray, Om: np.ndarray) -> float:
        """E = int [ A/2 |r''|^2 + C/2 Omega_3^2 ] ds (eq. st_rodE), by Clenshaw-Curtis quadrature."""
        J = self.jets(r)
        k2 = J["x_ss"] ** 2 + J["y_ss"] ** 2 + J["z_ss"] ** 2
        return float(self.weights @ (self.params.A / 2 * k2 + self.params.C / 2 * Om**2))

    @cached_property
    def weights(self) -> np.ndarray:
        """Clenshaw-Curtis quadrature weights of the solver's Chebyshev points (int f ds = w @ f), read-only."""
        w = clenshaw_curtis(self.params.n, self.params.L)
        w.flags.writeable = False
        return w

    def length(self, rep) -> float:
        """Length int |r'| ds of a state (values or representation), Clenshaw-Curtis quadrature."""
        J = self.jets(rep)
        return float(self.weights @ np.sqrt(J["x_s"] ** 2 + J["y_s"] ** 2 + J["z_s"] ** 2))

    # ------------------------------------------------------------------ implicit operators
    def _bc_rows(self, tangent=None):
        """Boundary rows (12, 3 (n + 4)) acting on the stacked representation, and a function t ->
        their right-hand side.

        Six rows per end: free r'' = r''' = 0; clamped r and r' prescribed; hinged r prescribed and
        r'' = 0.  A sliding end (``End.slide`` = axis a) keeps the two position rows across a and
        replaces the axial one by an identity of the unit-speed rod, d . r'' = 0 at a clamped end
        (r' = d) and t . r''' = -|r''|^2 = 0 at a hinged one (``tangent`` (3, n): the current or
        extrapolated tangent); its tension condition is F . a = 0 (no axial force)."""
        n = self.params.n
        m = n + 4
        E = np.eye(3)
        rows, vals = [], []

        def row(order, j, vec):
            out = np.zeros(3 * m)
            for i in range(3):
                if vec[i]:
                    out[i * m:(i + 1) * m] = vec[i] * self._R[order][j]
            return out

        for end, j in ((self.base, 0), (self.tip, n - 1)):
            if end.slide is None:
                orders = {"free": (2, 3), "clamped": (0, 1), "hinged": (0, 2)}[end.kind]
                for i in range(3):
                    for o in orders:
                        rows.append(row(o, j, E[i]))
                        vals.append((end, o, E[i]))
                continue
            for e in _across(end.slide):
                rows.append(row(0, j, e))
                vals.append((end, 0, e))
            o = 1 if end.kind == "clamped" else 2
            for i in range(3):
                rows.append(row(o, j, E[i]))
                vals.append((end, o, E[i]))
            if end.kind == "clamped":
                rows.append(row(2, j, np.asarray(end.direction, dtype=float)))
            else:
                t = np.asarray(tangent[:, j], dtype=float)
                rows.append(row(3, j, t / np.linalg.norm(t)))
            vals.append((end, None, None))

        def rhs(t):
            b = np.zeros(len(vals))
            for q, (end, o, e) in enumerate(vals):
                if o == 0:
                    pos = end.motion(t) if end.motion is not None else end.position
                    b[q] = e @ np.asarray(pos, dtype=float)
                elif o == 1:
                    b[q] = e @ np.asarray(end.direction, dtype=float)
            return b
        return np.array(rows), rhs

    def _shape_system(self, ops, c0, rhs, t_new, tstar=None, twist_rhs=None):
        """One implicit solve for the new representation (c, u), r = P c + Q^4 u, u = r'''' (every
        operator bounded, so the solve is well conditioned): c0 r - B r'''' - E3 r''' - E2 r'' = rhs
        at the points plus 4 boundary rows per component.

        With ``tstar`` (tangents (3, n)) the tension is implicit too: a tension increment dLambda
        enters the velocity (b_L dLambda + b_Ls dLambda'), and n rows close the system: the
        linearised constraint t*.r'_new = (1 + |t*|^2)/2 at the interior points, iterated (Newton,
        t* <- r'_new) until |r'_new| = 1 there to rounding, and one tension condition per end
        (dLambda = 0 at a free end, t.(b_L dLambda + b_Ls dLambda') = 0 at a clamped or hinged end).

        With ``twist_rhs`` the twist is solved together with the shape: the velocity gets
        g0 Omega_3 + g1 Omega_3', and c0 Omega_3 - (C/zeta_r) Omega_3'' - k . d_s(B r'''' + g0 Omega_3
        + g1 Omega_3') = twist_rhs with the twist boundary rows.

        The extra unknowns y = (Omega_3, dLambda) are eliminated by a Schur complement, which keeps
        every dense solve small (OpenBLAS threads systems above ~100 x 100, which is much slower for
        these sizes on a loaded machine).  Returns (c, u, dLambda or None, Omega_3 or None)."""
        p = self.params
        n = p.n
        m = n + 4
        B, E3, E2, bL, bLs, g0, g1, kb, slide = ops
        R = self._R
        D1, I = self.D[1], self.D[0]
        blocks = -(B[:, :, :, None] * R[4][None, None] + E3[:, :, :, None] * R[3][None, None]
                   + E2[:, :, :, None] * R[2][None, None])                   # (3, 3, n, m)
        for i in range(3):
            blocks[i, i] += c0 * R[0]
        Msys = np.concatenate([blocks.transpose(0, 2, 1, 3).reshape(3 * n, 3 * m), self._bcM], axis=0)
        b0 = np.concatenate([rhs.ravel(), self._bcb(t_new)])
        tw, tn = twist_rhs is not None, tstar is not None
        if not (tw or tn):
            sol = np.linalg.solve(Msys, b0).reshape(3, m)
            return sol[:, :4].copy(), sol[:, 4:].copy(), None, None
        ny = n * (tw + tn)
        Bxy = np.zeros((3 * n + 12, ny))
        Cyx = np.zeros((ny, 3 * m))
        Cyy = np.zeros((ny, ny))
        by = np.zeros(ny)
        o_t, o_l = 0, n * tw                                   # offsets of Omega and dLambda in y
        if tw:
            for i in range(3):
                Bxy[i * n:(i + 1) * n, o_t:o_t + n] = -(g0[i][:, None] * I + g1[i][:, None] * D1)
            Cyy[:n, o_t:o_t + n] = c0 * I - (p.C / p.zeta_r) * self.D[2]
            for k in range(3):
                Cyy[:n, o_t:o_t + n] -= kb[k][:, None] * (D1 @ (g0[k][:, None] * I + g1[k][:, None] * D1))
                for j in range(3):
                    Cyx[:n, j * m:(j + 1) * m] -= kb[k][:, None] * (D1 @ (B[k, j][:, None] * R[4]))
            by[:n] = twist_rhs
            for end, i in ((self.base, 0), (self.tip, n - 1)):
                Cyx[i] = 0.0
                Cyy[i] = 0.0
                if end.kind == "clamped":
                    Cyy[i, o_t:o_t + n] = D1[i]
                    by[i] = p.zeta_r * end.omega / p.C
                else:
                    Cyy[i, o_t + i] = 1.0
                    by[i] = 0.0
        inner = np.arange(1, n - 1)
        if tn:
            for i in range(3):
                Bxy[i * n:(i + 1) * n, o_l:o_l + n] = -(bL[i][:, None] * I + bLs[i][:, None] * D1)
            for end, j in ((self.base, 0), (self.tip, n - 1)):
                if end.kind == "free":
                    Cyy[o_l + j, o_l + j] = 1.0
                elif end.slide is not None:
                    # no axial force: Lambda + dLambda = Lambda + (A/t*.a) a.(r'''_new - r''')
                    a = np.asarray(end.slide)
                    coef = p.A / float(tstar[:, j] @ a)
                    Cyy[o_l + j, o_l + j] = 1.0
                    for i in range(3):
                        Cyx[o_l + j, i * m:(i + 1) * m] = -coef * a[i] * R[3][j]
                    by[o_l + j] = -slide[j]
                else:
                    tj = tstar[:, j]
                    Cyy[o_l + j, o_l:o_l + n] = (tj @ bL[:, j]) * I[j] + (tj @ bLs[:, j]) * D1[j]
        X = np.linalg.solve(Msys, np.concatenate([b0[:, None], Bxy], axis=1))
        x0, Xy = X[:, 0], X[:, 1:]
        S = Cyy - Cyx @ Xy
        ry = by - Cyx @ x0
        rows = o_l + inner
        R1 = R[1][inner]
        gprev = np.inf
        for _ in range(8 if tn else 1):
            if tn:   # constraint rows t*.r'_new = (1 + |t*|^2)/2 on the interior points
                Cr = np.concatenate([tstar[i, inner, None] * R1 for i in range(3)], axis=1)
                S[rows] = Cyy[rows] - Cr @ Xy
                ry[rows] = 0.5 * (1.0 + np.sum(tstar[:, inner] ** 2, axis=0)) - Cr @ x0
            y = np.linalg.solve(S, ry)
            cu = (x0 - Xy @ y).reshape(3, m)
            if not tn:
                break
            T = cu @ R[1].T
            g = float(np.max(np.abs(0.5 * (np.sum(T[:, inner] ** 2, axis=0) - 1.0))))
            tstar = T
            if g <= 1e-14 or (g <= 1e-12 and g > 0.25 * gprev):   # converged, or at rounding
                break
            gprev = g
        return (cu[:, :4].copy(), cu[:, 4:].copy(), y[o_l:o_l + n] if tn else None,
                y[o_t:o_t + n] if tw else None)

    def project(self, rep, tol: float = 1e-10, maxit: int = 10, strict: bool = True, t: float | None = None):
        """Restore |r'| = 1 at every point: Newton iterations of the minimum-norm correction of the
        representation (c, u) subject to the linearised constraint r'.dr' = (1 - |r'|^2)/2 and to the
        (homogeneous) boundary rows, so the boundary conditions are kept exactly.  Used on the initial
        state (a least-norm representation of unit-speed values is unit speed only to ~1e-7); the
        time steps keep |r'| = 1 through the implicit tension.

        With ``t`` the boundary rows at time t are imposed as well (inhomogeneous): the state is moved
        onto its end conditions, which a shape given by its values meets only to its interpolation
        error (r''(L) ~ 6e-3 for a driven filament's linear shape at Sp = 6, n = 16, where the
        homogeneous projection stalls at |r'|^2 - 1 ~ 1e-7); :meth:`solve` falls back to it when the
        homogeneous projection of the initial state does not converge.

        Returns (representation, number of iterations).  Raises DynamicsError if it does not converge
        (``strict``; otherwise the last iterate is returned).
        """
        n = self.params.n
        m = n + 4
        cu = np.concatenate(rep, axis=1)                   # (3, m)
        R1 = self._R[1]
        keep = np.ones(n, dtype=bool)
        keep[[i for end, i in ((self.base, 0), (self.tip, n - 1)) if end.kind == "clamped"]] = False
        gprev = np.inf
        for it in range(maxit + 1):
            T = cu @ R1.T                                   # (3, n) tangents
            g = 0.5 * (np.sum(T * T, axis=0) - 1.0)
            bres = np.zeros(self._bcM.shape[0]) if t is None else self._bcb(t) - self._bcM @ cu.ravel()
            gmax = float(max(np.max(np.abs(g)), np.max(np.abs(bres)) / self.params.L))
            if gmax <= tol or (gmax <= 100 * tol and gmax > 0.5 * gprev):   # converged, or at its floor
                return (cu[:, :4].copy(), cu[:, 4:].copy()), it
            gprev = gmax
            if it == maxit:
                break
            # at a clamped end r' is prescribed by a boundary row: its constraint row is redundant
            G = np.concatenate([T[i][keep, None] * R1[keep] for i in range(3)], axis=1)
            Acon = np.concatenate([G, self._bcM], axis=0)
            rhs = np.concatenate([-g[keep], bres])
            # minimum-norm step in the metric sum_k h^2k |d r^(k)|^2 (k = 0..4, h = L/n^2): a smooth
            # correction of the curve, not of the hidden coefficients of the representation
            Li = self._metric_inv_chol()
            Ablk = np.concatenate([Acon[:, i * m:(i + 1) * m] @ Li for i in range(3)], axis=1)
            z = np.linalg.lstsq(Ablk, rhs, rcond=None)[0].reshape(3, m)
            cu = cu + z @ Li.T
        if not strict:
            return (cu[:, :4].copy(), cu[:, 4:].copy()), maxit
        raise DynamicsError(f"inextensibility projection did not converge (max | |r'|^2 - 1 |/2 = {np.max(np.abs(g)):.2e}"
                            + (f", boundary rows off by {np.max(np.abs(bres)):.2e}" if t is not None else "") + ")")

    def _metric_inv_chol(self):
        """R^-1 with R^T R = H = sum_k h^2k R_k^T R_k (k = 0..4, h = L/n^2), per component (from a
        QR factorisation of the stacked, scaled jet maps, which avoids squaring their condition)."""
        if getattr(self, "_Linv", None) is None:
            h = self.params.L / self.params.n**2
            W = np.concatenate([h**k * self._R[k] for k in range(5)], axis=0)
            self._Linv = np.linalg.inv(np.linalg.qr(W, mode="r"))
        return self._Linv

    def _fix_ends(self, r):
        ends = []
        J = self.jets(r)
        for end, i in ((self.base, 0), (self.tip, self.params.n - 1)):
            if end.kind == "free":
                ends.append(end)
                continue
            pos = tuple(r[:, i]) if end.position is None else end.position
            d = tuple(np.array([J["x_s"][i], J["y_s"][i], J["z_s"][i]])) if end.direction is None else end.direction
            which = "base" if i == 0 else "tip"
            if np.linalg.norm(np.asarray(pos, float) - r[:, i]) > 1e-6 * self.params.L:
                raise DynamicsError(f"inconsistent boundary data: the {which} position {tuple(pos)} is not the initial "
                                    f"state's end point {tuple(r[:, i])}")
            if end.kind == "clamped" and abs(np.linalg.norm(np.asarray(d, float)) - 1) > 1e-6:
                raise DynamicsError(f"inconsistent boundary data: the clamped {which} direction {tuple(d)} is not a "
                                    "unit vector (the rod is inextensible)")
            if end.slide is not None and end.kind == "clamped" and abs(np.dot(d, end.slide)) < 1e-3:
                raise DynamicsError(f"inconsistent boundary data: the {which} slides along {end.slide}, across its "
                                    f"clamped direction {tuple(d)}")
            ends.append(replace(end, position=pos, direction=d))
        self.base, self.tip = ends
        # a sliding hinged end has a boundary row along the current tangent (rebuilt every step)
        self._tangent_rows = any(e.slide is not None and e.kind == "hinged" for e in ends)
        self._bcM, self._bcb = self._bc_rows(np.array([J["x_s"], J["y_s"], J["z_s"]]))

    # ------------------------------------------------------------------ time stepping
    def solve(self, r0: np.ndarray, Omega0: np.ndarray | None, t_end: float, dt: float, *,
              save_every: int = 1, progress: bool = False, checkpoint: str | None = None,
              implicit_tension: bool = True, order: int = 2, start_substeps: int | None = None) -> FilamentResult:
        """Integrate from (r0, Omega0) to t_end with step dt by SBDF of the given ``order`` (1, 2 or 3).

        Implicit: bending -A M r'''', the twist-bend coupling C (Omega_3 r' x r'')' (frozen
        coefficients, extrapolated), the twist diffusion and -- with ``implicit_tension`` (default)
        -- a tension increment enforcing |r'| = 1 at the new time (Newton-iterated to rounding).
        The first interval is covered by ``start_substeps`` smaller steps (default 1, 4, 16 for
        orders 1, 2, 3) so that the start-up does not spoil the order.  The initial state is
        projected onto |r'| = 1 (:meth:`project`) when ``implicit_tension`` is on.

        Raises :class:`~symgeom.errors.DynamicsError` on a non-finite state or a blow-up,
        with the last good state in ``err.state`` (and written to ``checkpoint`` if given).
        """
        p = self.params
        r = np.array(r0, dtype=float)
        if r.shape != (3, p.n):
            raise DynamicsError(f"r0 has shape {r.shape}, expected (3, n) = (3, {p.n})")
        Om = np.zeros(p.n) if Omega0 is None else np.array(Omega0, dtype=float)
        if Om.shape != (p.n,):
            raise DynamicsError(f"Omega0 has shape {Om.shape}, expected ({p.n},)")
        if not (np.all(np.isfinite(r)) and np.all(np.isfinite(Om))):
            raise DynamicsError("initial state contains non-finite values")
        if not (dt > 0 and np.isfinite(dt) and t_end >= 0):
            raise DynamicsError(f"need dt > 0 and t_end >= 0, got dt={dt!r}, t_end={t_end!r}")
        if order not in _SBDF:
            raise DynamicsError(f"order must be 1, 2 or 3, got {order!r}")
        self.base, self.tip = self._ends0
        self._fix_ends(r)
        nsteps = max(1, int(np.ceil(t_end / dt - 1e-12)))
        dt = t_end / nsteps
        msub = {1: 1, 2: 4, 3: 16}[order] if start_substeps is None else int(start_substeps)
        R1 = self._R[1]

        def tangent(rr):
            return np.concatenate(rr, axis=1) @ R1.T

        def drift(rr):
            T = tangent(rr)
            return float(np.max(np.abs(np.sqrt(np.sum(T * T, axis=0)) - 1)))

        def entry(rep_, Om_, t_, h):
            Nr, Nt, ops, _, _ = self._stage(rep_, Om_, t_, h)
            return (self.values(rep_), Om_, Nr, Nt, ops, tangent(rep_))

        def step(hist, h, t_new):
            """One SBDF step of size h from hist (newest first, uniformly spaced by h)."""
            a0, a = _SBDF[len(hist)]
            bx = _EXTRAP[len(hist)]
            rhs_r = -sum(aj * e[0] for aj, e in zip(a, hist)) / h + sum(bj * e[2] for bj, e in zip(bx, hist))
            ops_x = tuple(sum(bj * e[4][q] for bj, e in zip(bx, hist)) for q in range(len(hist[0][4])))
            tstar = sum(bj * e[5] for bj, e in zip(bx, hist)) if implicit_tension else None
            if self._tangent_rows:      # a sliding hinged end: its row t.r''' = 0 at the extrapolated tangent
                self._bcM, self._bcb = self._bc_rows(sum(bj * e[5] for bj, e in zip(bx, hist)))
            coupled = hist[0][3] is not None and p.C > 0
            rhs_t = None
            if coupled:
                rhs_t = -sum(aj * e[1] for aj, e in zip(a, hist)) / h + sum(bj * e[3] for bj, e in zip(bx, hist))
            c, u, _, Om_c = self._shape_system(ops_x, a0 / h, rhs_r, t_new, tstar, rhs_t)
            if implicit_tension and np.all(np.isfinite(u)) and 1e-10 < drift((c, u)) < 1e-3:
                # the constraint rows cover the interior points; a free or hinged end point is
                # brought back by the (then tiny) projection
                (c, u), _ = self.project((c, u), strict=False)
            if coupled:
                Om_new = Om_c
            elif hist[0][3] is None:
                Om_new = hist[0][1]
            else:     # C = 0: no twist diffusion, no coupling; Omega_3 is advected explicitly
                Om_new = (-sum(aj * e[1] for aj, e in zip(a, hist)) / h
                          + sum(bj * e[3] for bj, e in zip(bx, hist))) / (a0 / h)
            return (c, u), Om_new

        rep = self.represent(r)
        if implicit_tension:
            try:
                rep, _ = self.project(rep)
            except DynamicsError:
                # the values miss their end conditions (interpolation error of a given shape, e.g. the
                # driven filament's linear state at large Sp): move them onto the end conditions as well
                try:
                    rep, _ = self.project(rep, t=0.0)
                except DynamicsError as e:
                    raise DynamicsError(f"initial state: {e}") from None
        L0 = self.length(rep)
        ts, rs, Os, ds, ls = [0.0], [r.copy()], [Om.copy()], [drift(rep)], [0.0]
        hist = []
        for k in range(1, nsteps + 1):
            t_new = k * dt
            rv = self.values(rep)
            try:
                if k == 1:
                    # start-up: msub substeps over [0, dt] with the order ramping up
                    h = dt / msub
                    sub = [entry(rep, Om, 0.0, h)]
                    rep_new, Om_new = rep, Om
                    for j in range(1, msub + 1):
                        rep_new, Om_new = step(sub, h, j * h)
                        self._check(rep_new, Om_new, drift)
                        if j < msub:
                            sub = [entry(rep_new, Om_new, j * h, h)] + sub[:order - 1]
                    hist = [entry(rep, Om, 0.0, dt)]
                else:
                    rep_new, Om_new = step(hist, dt, t_new)
                bad = not self._check(rep_new, Om_new, drift)
            except (np.linalg.LinAlgError, DynamicsError) as e:
                raise self._fail(f"step failed at t = {t_new:.6g}: {e}", rv, Om, checkpoint, t_new - dt) from None
            if bad:
                raise self._fail(f"the filament run blew up at t = {t_new:.6g} (step {k}); reduce dt",
                                 rv, Om, checkpoint, t_new - dt)
            rep, Om = rep_new, Om_new
            if k < nsteps:
                try:
                    hist = [entry(rep, Om, t_new, dt)] + hist[:order - 1]
                except (np.linalg.LinAlgError, DynamicsError) as e:
                    raise self._fail(f"step failed at t = {t_new:.6g}: {e}", self.values(rep), Om, checkpoint,
                                     t_new) from None
            if k % save_every == 0 or k == nsteps:
                ts.append(t_new)
                rs.append(self.values(rep))
                Os.append(Om.copy())
                ds.append(drift(rep))
                ls.append(self.length(rep) / L0 - 1.0)
            if progress and (k % max(1, nsteps // 50) == 0 or k == nsteps):
                frac = k / nsteps
                sys.stderr.write(f"\r[{'#' * int(40 * frac):40s}] {100 * frac:5.1f}%  t = {t_new:.4g}")
                if k == nsteps:
                    sys.stderr.write("\n")
        return FilamentResult(np.array(ts), np.array(rs), np.array(Os), np.array(ds), self.s, p, nsteps,
                              length_change=np.array(ls))

    @staticmethod
    def _check(rep, Om, drift) -> bool:
        """False for a non-finite or blown-up state (|r'| off by more than 10 %)."""
        return bool(np.all(np.isfinite(rep[0])) and np.all(np.isfinite(rep[1])) and np.all(np.isfinite(Om))
                    and drift(rep) <= 0.1)

    def _fail(self, msg, r, Om, checkpoint, t):
        err = DynamicsError(msg + (f"; last good state written to {checkpoint}.npz" if checkpoint else
                                   "; last good state kept in err.state"))
        err.state = (r.copy(), Om.copy(), t)
        if checkpoint:
            FilamentResult(np.array([t]), r[None], Om[None], np.array([0.0]), self.s, self.params, 0,
                           False, msg).save(checkpoint)
        return err
