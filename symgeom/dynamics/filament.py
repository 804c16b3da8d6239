"""Nonlinear resistive-force-theory dynamics of an inextensible, twistable rod (Sec. III E).

The right-hand sides are the generated module ``generated/filament_rft.py``, emitted by
``symgeom generate`` from :func:`symgeom.mechanics.rod_motion.rft_equations` (the derived forms of
eqs. F, reqn, LambdaEqn, tanmbal and twisteqn -- nothing here is typed in from the review):

* centerline velocity  d_t r = f_par/zeta_par + f_perp/zeta_perp, f = F'            (eq. reqn)
* tension: the explicit second-order ODE  Lambda'' + a1 Lambda' + a0 Lambda = rhs     (eq. LambdaEqn)
  solved as a boundary-value problem at every step;
* twist:  d_t Omega_3 = C Omega_3''/zeta_r + r' x r'' . (d_t r)'                       (eq. twisteqn)

Discretisation: Chebyshev collocation in s on [0, L].  Time stepping: second-order semi-implicit
BDF (SBDF2).  The stiff bending term -A M(r') r'''' (M the RFT mobility, frozen at the
extrapolated state) and the twist diffusion C Omega_3''/zeta_r are implicit; everything else is
explicit.  Explicit stepping would need dt <~ ds^4 zeta_perp/(8A).  Inextensibility: the tension
equation keeps d_t |r'|^2 = 0; the drift of |r'| is corrected by the standard penalty
(Tornberg & Shelley 2004) r'.(d_t r)' = beta (1 - |r'|^2)/2, i.e. zeta_par beta (1 - |r'|^2)/2
added to the tension equation's right-hand side (``FilamentParams.penalty`` = beta dt).

Boundary conditions (:class:`End`): ``free`` (r'' = r''' = 0, Lambda = 0, Omega_3 = 0),
``clamped`` (r and r' prescribed, r'.v = r'.(prescribed velocity) for the tension, Omega_3' =
zeta_r omega/C with ``omega`` the motor rate), ``hinged`` (r prescribed, r'' = 0, Omega_3 = 0).
A prescribed end motion ``position(t)`` drives the end (the driven-filament problem); a background
flow ``flow(x) -> u`` enters through the velocity relative to the fluid.

Examples
--------
>>> p = FilamentParams(A=1.0, C=1.0, zeta_perp=1.0, zeta_par=0.5, zeta_r=1.0, L=1.0, n=16)
>>> rod = Filament(p, base=End("clamped"), tip=End("free"))
>>> rod.s.shape
(16,)
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
from dataclasses import asdict, dataclass, field
from typing import Callable

import numpy as np

from ..errors import DynamicsError, SymgeomError

__all__ = ["FilamentParams", "End", "Filament", "FilamentResult", "straight_state", "beam_mode", "planar_from_angle"]

_JET_NAMES = [f"{c}_{'s' * k}" for c in "xyz" for k in range(1, 6)]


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
    motion : optional ``t -> position`` prescribing the end's motion (``velocity`` its derivative).
    """

    kind: str = "free"
    position: tuple | None = None
    direction: tuple | None = None
    omega: float = 0.0
    motion: Callable | None = None
    velocity: Callable | None = None

    def __post_init__(self):
        if self.kind not in ("free", "clamped", "hinged"):
            raise SymgeomError(f"End.kind must be free, clamped or hinged, got {self.kind!r}")
        if self.motion is not None and self.velocity is None:
            raise SymgeomError("End.motion needs End.velocity (its time derivative) for the tension condition")
        if self.kind == "free" and (self.motion is not None or self.omega):
            raise SymgeomError("a free end cannot have a prescribed motion or a motor")


@dataclass(frozen=True)
class FilamentResult:
    """solve_ivp-style result: ``t``, ``y`` (packed states, one column per saved time), plus
    ``r`` (nt, 3, n), ``Omega3`` (nt, n), ``length_drift`` (max | |r'| - 1 | per saved time)."""

    t: np.ndarray
    r: np.ndarray
    Omega3: np.ndarray
    length_drift: np.ndarray
    s: np.ndarray
    params: FilamentParams
    nsteps: int
    success: bool = True
    message: str = "ok"

    @property
    def y(self):
        return np.concatenate([self.r.reshape(len(self.t), -1), self.Omega3], axis=1).T

    def save(self, path: str) -> tuple[str, str]:
        """Write ``path.npz`` (arrays) and ``path.json`` (parameters, provenance) atomically."""
        from .._version import __version__
        base = os.fspath(path)
        d = os.path.dirname(os.path.abspath(base)) or "."
        fd, tmp = tempfile.mkstemp(dir=d, suffix=".npz")
        os.close(fd)
        np.savez(tmp, t=self.t, r=self.r, Omega3=self.Omega3, s=self.s, length_drift=self.length_drift)
        os.chmod(tmp, 0o644)
        os.replace(tmp, base + ".npz")
        meta = {"params": asdict(self.params), "nsteps": self.nsteps, "success": self.success,
                "message": self.message, "symgeom": __version__}
        fd, tmp = tempfile.mkstemp(dir=d, suffix=".json")
        with os.fdopen(fd, "w") as f:
            json.dump(meta, f, indent=1, sort_keys=True)
        os.chmod(tmp, 0o644)
        os.replace(tmp, base + ".json")
        return base + ".npz", base + ".json"


def _cheb(n: int, L: float):
    from ..solvers.spectral import chebyshev_differentiation, chebyshev_points
    x = chebyshev_points(n)          # +1 .. -1
    s = (1 - x) * L / 2              # 0 .. L
    D = -(2.0 / L) * chebyshev_differentiation(n)
    return s, D


def _kernel():
    from ..codegen import load
    return load("filament_rft")


def _fact(k):
    return float(np.prod(np.arange(1, k + 1))) if k > 0 else 1.0


def _integration(n: int, L: float) -> np.ndarray:
    """Matrix Q with (Q f)(s_j) = int_0^{s_j} f ds on the Chebyshev points (exact for polynomials of
    degree < n; bounded norm, unlike powers of the differentiation matrix)."""
    from ..solvers.spectral import chebyshev_points
    x = chebyshev_points(n)
    V = np.cos(np.outer(np.arccos(np.clip(x, -1, 1)), np.arange(n)))   # V[j, k] = T_k(x_j)
    Vinv = np.linalg.inv(V)
    Cint = np.zeros((n + 1, n))                                         # antiderivative coefficients
    Cint[1, 0] = 1.0
    if n > 1:
        Cint[2, 1] = 0.25
    for k in range(2, n):
        Cint[k + 1, k] += 1.0 / (2 * (k + 1))
        Cint[k - 1, k] -= 1.0 / (2 * (k - 1))
    Vf = np.cos(np.outer(np.arccos(np.clip(x, -1, 1)), np.arange(n + 1)))
    one = np.ones(n + 1)                                                # T_k(1) = 1
    # s = (1 - x) L/2: int_0^s f ds' = (L/2) (F(1) - F(x))
    return (L / 2) * ((one[None, :] - Vf) @ Cint @ Vinv)


class Filament:
    """An RFT filament on Chebyshev points (see the module docstring)."""

    def __init__(self, params: FilamentParams, *, base: End = End("clamped"), tip: End = End("free"),
                 flow: Callable | None = None):
        self.params = params
        self._ends0 = (base, tip)       # as given; solve() resolves positions from each initial state
        self.base, self.tip = base, tip
        self.flow = flow
        self.s, D1 = _cheb(params.n, params.L)
        self.D = [np.eye(params.n), D1]
        for _ in range(4):
            self.D.append(self.D[-1] @ D1)
        Q = _integration(params.n, params.L)
        self.Q = [np.eye(params.n), Q, Q @ Q, Q @ Q @ Q, Q @ Q @ Q @ Q]
        sv = self.s
        # r = c0 + c1 s + c2 s^2/2 + c3 s^3/6 + Q^4 u,  u = r^(4) (integral formulation)
        self._P = [np.stack([sv**k / _fact(k) for k in range(4)], axis=1)]
        for m in range(1, 5):
            self._P.append(np.stack([(sv ** (k - m) / _fact(k - m) if k >= m else 0 * sv) for k in range(4)], axis=1))
        self._k = _kernel()
        self._pars = dict(A=params.A, C=params.C, zeta_perp=params.zeta_perp, zeta_par=params.zeta_par)

    # ------------------------------------------------------------------ pieces
    def represent(self, r: np.ndarray):
        """(cubic coefficients (3, 4), u = r^(4) (3, n)) of a state given by its values, least norm."""
        n = self.params.n
        Mrep = np.concatenate([self._P[0], self.Q[4]], axis=1)
        sol = np.linalg.lstsq(Mrep, r.T, rcond=None)[0]
        return sol[:4].T.copy(), sol[4:].T.copy()

    def values(self, rep) -> np.ndarray:
        c, u = rep
        return np.array([self._P[0] @ c[i] + self.Q[4] @ u[i] for i in range(3)])

    def jets_rep(self, rep) -> dict:
        """Jets r' .. r^(5) from the integral representation (only r^(5) uses a derivative)."""
        c, u = rep
        out = {}
        for i, comp in enumerate("xyz"):
            for k in range(1, 5):
                out[f"{comp}_{'s' * k}"] = self._P[k] @ c[i] + self.Q[4 - k] @ u[i]
            out[f"{comp}_sssss"] = self.D[1] @ u[i]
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

    def tension(self, r, Om: np.ndarray, t: float = 0.0, dt: float | None = None) -> np.ndarray:
        """Solve the tension boundary-value problem for the current state.

        With ``dt`` the inextensibility penalty zeta_par (penalty/dt)(1 - |r'|^2)/2 is added."""
        p = self.params
        J = self.jets(r)
        co = self._k.tension_coefficients(**{k: J[k] for k in _JET_NAMES if not k.endswith("sssss")},
                                          Omega3=Om, **{k: v for k, v in self._pars.items()})
        a2, a1, a0, rhs = (np.asarray(c) * np.ones(p.n) for c in co)
        tt = np.array([J["x_s"], J["y_s"], J["z_s"]])
        stretch = 1.0 - np.sum(tt * tt, axis=0)
        if dt:
            rhs = rhs + p.zeta_par * (p.penalty / dt) * stretch / 2
        M = a2[:, None] * self.D[2] + a1[:, None] * self.D[1] + a0[:, None] * self.D[0]
        b = rhs.copy()
        Oms = self.D[1] @ Om
        for end, i in ((self.base, 0), (self.tip, p.n - 1)):
            row = np.zeros(p.n)
            if end.kind == "free":
                row[i] = 1.0
                M[i], b[i] = row, 0.0
                continue
            # the end moves with its prescribed velocity: r'.v = r'.V_end, v linear in (Lambda, Lambda')
            Ji = {k: v[i:i + 1] for k, v in J.items()}
            z1 = np.zeros(1)
            v0 = self._velocity(Ji, Om[i:i + 1], Oms[i:i + 1], z1, z1)[:, 0]
            vL = self._velocity(Ji, Om[i:i + 1], Oms[i:i + 1], z1 + 1, z1)[:, 0] - v0
            vLs = self._velocity(Ji, Om[i:i + 1], Oms[i:i + 1], z1, z1 + 1)[:, 0] - v0
            ti = tt[:, i]
            Vend = np.zeros(3) if end.velocity is None else np.asarray(end.velocity(t), dtype=float)
            if self.flow is not None:
                rv = self.values(r) if isinstance(r, tuple) else r
                Vend = Vend - np.asarray(self.flow(rv[:, i]), dtype=float)
            row = ti @ vL * np.eye(p.n)[i] + ti @ vLs * self.D[1][i]
            M[i], b[i] = row, ti @ (Vend - v0)
        return np.linalg.solve(M, b)

    def velocity(self, r, Om: np.ndarray, t: float = 0.0, dt: float | None = None):
        """(d_t r, Lambda) for the current state (generated velocity with the solved tension)."""
        Lam = self.tension(r, Om, t, dt)
        J = self.jets(r)
        v = self._velocity(J, Om, self.D[1] @ Om, Lam, self.D[1] @ Lam)
        if self.flow is not None:
            v = v + np.array([self.flow(r[:, j]) for j in range(self.params.n)]).T
        return v, Lam

    def twist_rate(self, r: np.ndarray, Om: np.ndarray, Lam: np.ndarray) -> np.ndarray:
        J = self.jets(r)
        return np.asarray(self._k.twist_rate(**J, Omega3=Om, Omega3_s=self.D[1] @ Om, Omega3_ss=self.D[2] @ Om,
                                             Lambda=Lam, A=self.params.A, C=self.params.C,
                                             zeta_perp=self.params.zeta_perp, zeta_r=self.params.zeta_r)) \
            * np.ones(self.params.n)

    def fun(self, t: float, y: np.ndarray) -> np.ndarray:
        """scipy-compatible right-hand side dy/dt for y = (x, y, z, Omega3) packed on the grid."""
        n = self.params.n
        r, Om = y[:3 * n].reshape(3, n), y[3 * n:]
        v, Lam = self.velocity(r, Om, t)
        return np.concatenate([v.ravel(), self.twist_rate(r, Om, Lam)])

    def energy(self, r: np.ndarray, Om: np.ndarray) -> float:
        """E = int [ A/2 |r''|^2 + C/2 Omega_3^2 ] ds (eq. st_rodE), by Clenshaw-Curtis quadrature."""
        J = self.jets(r)
        k2 = J["x_ss"] ** 2 + J["y_ss"] ** 2 + J["z_ss"] ** 2
        return float(self._weights() @ (self.params.A / 2 * k2 + self.params.C / 2 * Om**2))

    def _weights(self):
        n = self.params.n
        N = n - 1
        theta = np.pi * np.arange(n) / N
        w = np.zeros(n)
        v = np.ones(N - 1)
        if N % 2 == 0:
            w[0] = w[N] = 1.0 / (N**2 - 1)
            for k in range(1, N // 2):
                v -= 2 * np.cos(2 * k * theta[1:-1]) / (4 * k**2 - 1)
            v -= np.cos(N * theta[1:-1]) / (N**2 - 1)
        else:
            w[0] = w[N] = 1.0 / N**2
            for k in range(1, (N - 1) // 2 + 1):
                v -= 2 * np.cos(2 * k * theta[1:-1]) / (4 * k**2 - 1)
        w[1:-1] = 2 * v / N
        return w * self.params.L / 2

    # ------------------------------------------------------------------ implicit operators
    def _shape_system(self, B, c0, rhs, t_new):
        """Solve c0 r - B r^(4) = rhs (values at the points) plus 4 boundary rows per component, for
        the new representation (c, u) with r = P c + Q^4 u, u = r^(4): every operator is bounded, so
        the solve is well conditioned (no powers of the differentiation matrix)."""
        n = self.params.n
        m = n + 4
        Msys = np.zeros((3 * m, 3 * m))
        b = np.zeros(3 * m)
        P, Q = self._P, self.Q
        for i in range(3):
            rows = slice(i * n, (i + 1) * n)
            Msys[rows, i * m:i * m + 4] = c0 * P[0]
            Msys[rows, i * m + 4:(i + 1) * m] = c0 * Q[4]
            for k in range(3):
                Msys[rows, k * m + 4:(k + 1) * m] -= np.diag(B[i, k])
            b[rows] = rhs[i]
        row = 3 * n
        for end, j in ((self.base, 0), (self.tip, n - 1)):
            pos = end.motion(t_new) if end.motion is not None else end.position
            if end.kind == "free":
                orders, vals = (2, 3), (lambda i: 0.0, lambda i: 0.0)
            elif end.kind == "clamped":
                orders, vals = (0, 1), (lambda i: pos[i], lambda i: end.direction[i])
            else:
                orders, vals = (0, 2), (lambda i: pos[i], lambda i: 0.0)
            for i in range(3):
                for o, val in zip(orders, vals):
                    Msys[row, i * m:i * m + 4] = P[o][j]
                    Msys[row, i * m + 4:(i + 1) * m] = Q[4 - o][j]
                    b[row] = val(i)
                    row += 1
        sol = np.linalg.solve(Msys, b).reshape(3, m)
        return sol[:, :4].copy(), sol[:, 4:].copy()

    def _twist_system(self, c0, rhs):
        n, p = self.params.n, self.params
        Msys = c0 * np.eye(n) - (p.C / p.zeta_r) * self.D[2]
        b = rhs.copy()
        for end, i in ((self.base, 0), (self.tip, n - 1)):
            if end.kind == "clamped":
                Msys[i] = self.D[1][i]
                b[i] = p.zeta_r * end.omega / p.C if p.C > 0 else 0.0
            else:
                Msys[i] = np.eye(n)[i]
                b[i] = 0.0
        if p.C == 0:
            return rhs / c0
        return np.linalg.solve(Msys, b)

    def _fix_ends(self, r):
        ends = []
        for end, i in ((self.base, 0), (self.tip, self.params.n - 1)):
            if end.kind == "free":
                ends.append(end)
                continue
            J = self.jets(r)
            pos = tuple(r[:, i]) if end.position is None else end.position
            d = tuple(np.array([J["x_s"][i], J["y_s"][i], J["z_s"][i]])) if end.direction is None else end.direction
            ends.append(End(end.kind, pos, d, end.omega, end.motion, end.velocity))
        self.base, self.tip = ends

    # ------------------------------------------------------------------ time stepping
    def solve(self, r0: np.ndarray, Omega0: np.ndarray | None, t_end: float, dt: float, *,
              save_every: int = 1, progress: bool = False, checkpoint: str | None = None) -> FilamentResult:
        """Integrate from (r0, Omega0) to t_end with SBDF2 and step dt.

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
        self.base, self.tip = self._ends0
        self._fix_ends(r)
        nsteps = max(1, int(np.ceil(t_end / dt - 1e-12)))
        dt = t_end / nsteps
        n = p.n
        kt = p.C / p.zeta_r

        def drift(rr):
            J = self.jets(rr)
            return float(np.max(np.abs(np.sqrt(J["x_s"] ** 2 + J["y_s"] ** 2 + J["z_s"] ** 2) - 1)))

        def explicit(rr, OO, t):
            """Velocity split v = v0 + B r^(4) (B from the generated velocity, which is linear in r^(4)),
            so that D^4 r enters only through the implicit solve; and the non-diffusive twist rate."""
            Lam = self.tension(rr, OO, t, dt)
            J = self.jets(rr)
            for c in "xyz":
                J[f"{c}_ssss"] = np.zeros(n)
            Oms, Lams = self.D[1] @ OO, self.D[1] @ Lam
            v0 = self._velocity(J, OO, Oms, Lam, Lams)
            B = np.empty((3, 3, n))
            for j, c in enumerate("xyz"):
                J[f"{c}_ssss"] = np.ones(n)
                B[:, j] = self._velocity(J, OO, Oms, Lam, Lams) - v0
                J[f"{c}_ssss"] = np.zeros(n)
            if self.flow is not None:
                rv_ = self.values(rr)
                v0 = v0 + np.array([self.flow(rv_[:, j]) for j in range(n)]).T
            tw = self.twist_rate(rr, OO, Lam) - kt * (self.D[2] @ OO)
            return v0, tw, B

        rep = self.represent(r)
        ts, rs, Os, ds = [0.0], [r.copy()], [Om.copy()], [drift(rep)]
        prev = None
        for k in range(1, nsteps + 1):
            t_new = k * dt
            rv = self.values(rep)
            try:
                Nr, Nt, B = explicit(rep, Om, t_new - dt)
                if prev is None:  # SBDF1 start
                    rep_new = self._shape_system(B, 1.0 / dt, rv / dt + Nr, t_new)
                    Om_new = self._twist_system(1.0 / dt, Om / dt + Nt)
                else:
                    rv_old, Om_old, Nr_old, Nt_old, B_old = prev
                    rep_new = self._shape_system(2 * B - B_old, 1.5 / dt,
                                                 (2 * rv - 0.5 * rv_old) / dt + 2 * Nr - Nr_old, t_new)
                    Om_new = self._twist_system(1.5 / dt, (2 * Om - 0.5 * Om_old) / dt + 2 * Nt - Nt_old)
            except np.linalg.LinAlgError as e:
                raise self._fail(f"linear solve failed at t = {t_new:.6g}: {e}", rv, Om, checkpoint, t_new - dt)
            bad = not (np.all(np.isfinite(rep_new[1])) and np.all(np.isfinite(Om_new)))
            if bad or drift(rep_new) > 0.1:
                raise self._fail(f"the filament run blew up at t = {t_new:.6g} (step {k}); reduce dt",
                                 rv, Om, checkpoint, t_new - dt)
            prev = (rv, Om, Nr, Nt, B)
            rep, Om = rep_new, Om_new
            if k % save_every == 0 or k == nsteps:
                ts.append(t_new)
                rs.append(self.values(rep))
                Os.append(Om.copy())
                ds.append(drift(rep))
            if progress and (k % max(1, nsteps // 50) == 0 or k == nsteps):
                frac = k / nsteps
                sys.stderr.write(f"\r[{'#' * int(40 * frac):40s}] {100 * frac:5.1f}%  t = {t_new:.4g}")
                if k == nsteps:
                    sys.stderr.write("\n")
        return FilamentResult(np.array(ts), np.array(rs), np.array(Os), np.array(ds), self.s, p, nsteps)

    def _fail(self, msg, r, Om, checkpoint, t):
        err = DynamicsError(msg + (f"; last good state written to {checkpoint}.npz" if checkpoint else
                                   "; last good state kept in err.state"))
        err.state = (r.copy(), Om.copy(), t)
        if checkpoint:
            FilamentResult(np.array([t]), r[None], Om[None], np.array([0.0]), self.s, self.params, 0,
                           False, msg).save(checkpoint)
        return err


def straight_state(params: FilamentParams) -> np.ndarray:
    """The straight rod r = (0, 0, s) on the grid."""
    s, _ = _cheb(params.n, params.L)
    return np.array([np.zeros_like(s), np.zeros_like(s), s])


def beam_mode(kind: str, s: np.ndarray, L: float) -> tuple[np.ndarray, float]:
    """Lowest bending eigenmode (shape, beta) of a free-free or clamped-free beam.

    beta solves cos(beta) cosh(beta) = 1 (free-free) or -1 (clamped-free); the decay rate of the mode
    under RFT is beta^4 A/(zeta_perp L^4).
    """
    from scipy.optimize import brentq
    if kind == "free-free":
        b = brentq(lambda x: np.cos(x) * np.cosh(x) - 1, 4.0, 5.0, xtol=1e-15)
        sig = (np.cosh(b) - np.cos(b)) / (np.sinh(b) - np.sin(b))
        x = b * s / L
        return np.cosh(x) + np.cos(x) - sig * (np.sinh(x) + np.sin(x)), b
    if kind == "clamped-free":
        b = brentq(lambda x: np.cos(x) * np.cosh(x) + 1, 1.5, 2.5, xtol=1e-15)
        sig = (np.cosh(b) + np.cos(b)) / (np.sinh(b) + np.sin(b))
        x = b * s / L
        return np.cosh(x) - np.cos(x) - sig * (np.sinh(x) - np.sin(x)), b
    raise SymgeomError(f"beam_mode: kind must be 'free-free' or 'clamped-free', got {kind!r}")


def planar_from_angle(params: FilamentParams, theta: Callable) -> np.ndarray:
    """A unit-speed planar centerline r(s) = int_0^s (sin theta, 0, cos theta) ds on the grid.

    ``theta(s)`` is the tangent angle from the z axis; the integral is spectral (exact unit speed to
    rounding), which makes it the right initial state for tests of inextensibility.
    """
    s, _ = _cheb(params.n, params.L)
    Q = _integration(params.n, params.L)
    th = np.asarray(theta(s), dtype=float)
    return np.array([Q @ np.sin(th), np.zeros_like(s), Q @ np.cos(th)])
