"""The scale analysis of Sec. II and the keep/drop rules behind :func:`symgeom.scenes.plan.plan`.

Every decision compares a dimensionless ratio with a threshold, and says so in the term's reason:

* **drop** a term whose ratio to the dominant physics is below ``DROP`` (0.1); a dropped term (or a
  constraint) is *flagged* when its ratio is within a factor ``FLAG`` (10) of the threshold, i.e.
  in [0.01, 0.1): the decision is fragile and the user should check it;
* **stretching** becomes the inextensibility (filament) or incompressibility (membrane) constraint when
  tau_s/tau_b < DROP: filament tau_s/tau_b ~ (a/L)^2 (Sec. II B), membrane tau_s/tau_b = kappa/(k L^2)
  (Sec. II C: eta L/k over eta L^3/kappa);
* **twist** is kept when a motor imposes it (omega0 > 0, Sec. III F); otherwise it is dropped for the
  relaxation or driving of an untwisted rod: twist decouples from the shape at linear order
  (Sec. III F, "perturbations in shape and twist may be studied independently"), the coupling being
  second order, ratio (amplitude/L)^2;
* **membrane viscosity** of a tube is kept when l_SD/a >= DROP (Sec. II C: surface viscosity
  dominates when l_SD q > 1, with q ~ 1/a); for a flat ripple it is dropped whatever l_SD q: with no
  tangential flow at linear order it does not enter (Sec. IV D);
* **solvent viscosity** is kept for tubes at every l_SD/a: the dynamical factor Lambda -> 0 as q -> 0
  forces the rate to vanish at long wavelength (Sec. IV E);
* **tension** on a flat membrane is dropped when gamma/(kappa q^2) < DROP at the smallest q;
* **background flow** (a filament with ``shear_rate`` or ``strain_rate``, both ends free) is kept, with
  the elasto-viscous number mu_bar = zeta_perp rate L^4/A (flow stress over bending) reported;
* **inertia** is dropped when the (unsteady) Reynolds number rho l^2/(eta tau) < DROP (Sec. II B); no
  model carries inertia, so Re >= 1 is an error;
* **spontaneous curvature** (when listed) is dropped when |c0| a (tube) or |c0|/q_min (flat) < DROP;
  no model carries it, so a larger value is an error;
* **thermal fluctuations** are dropped when L/l_p < DROP (Sec. II A; l_p = A/(k_B T) for a filament,
  l_mol exp(2 pi kappa/(k_B T)) for a membrane); above, the term is flagged (the review's models are
  deterministic);
* **hydrodynamic interactions** (slender-body vs resistive force theory) are dropped with the error
  estimate 1/ln(L/a) (Sec. III D), flagged when 1/ln(L/a) >= 0.2.

``keep_all=True`` keeps every term a model can carry (twist, tension, membrane viscosity) -- the
benchmark's reference; constraints and inertia are not affected.
"""

from __future__ import annotations

import math

from ..mechanics import scales as sc
from .plan import Scale, Term
from .scene import SceneError

__all__ = ["analyse", "DROP", "FLAG", "RFT_FLAG", "REQUIRED", "WATER_DENSITY", "ROOM_TEMPERATURE", "L_MOL"]

DROP = 0.1
"""A term is dropped when its ratio to the dominant physics is below this."""
FLAG = 10.0
"""A dropped term is flagged when its ratio is within this factor of DROP."""
RFT_FLAG = 0.2
"""Resistive force theory is flagged when its error estimate 1/ln(L/a) exceeds this."""
WATER_DENSITY = 1000.0
ROOM_TEMPERATURE = 300.0
L_MOL = 1e-9
"""Molecular length of the review (membrane thickness, Sec. II A), m."""

REQUIRED = {
    "filament.twirling": ("L", "A", "zeta_perp", "zeta_r", "omega0"),
    "filament.twirling.dynamics": ("L", "A", "C", "zeta_perp", "zeta_par", "zeta_r", "omega0"),
    "filament.relaxation": ("L", "A", "zeta_perp", "zeta_par"),
    "filament.driven": ("L", "A", "zeta_perp", "zeta_par", "omega", "amplitude"),
    "filament.flow": ("L", "A", "zeta_perp", "zeta_par"),
    "membrane.ripple": ("kappa", "eta"),
    "membrane.flat.dynamics": ("kappa", "eta", "L"),
    "tube.pearling": ("kappa", "a", "eta", "eta_s", "pbar"),
    "tube.buckling": ("kappa", "a", "eta", "eta_s", "pbar"),
    "tube.tether": ("kappa", "gamma"),
}
"""Parameters the plan checks before choosing a model (the runner checks its own)."""


def _f(x) -> str:
    return f"{x:.3g}"


def _dropped(name, ratio, what, *, threshold=DROP):
    """A drop decision for a ratio below threshold (flagged near it)."""
    return Term(name, "dropped", f"{what} = {_f(ratio)} < {threshold:g} -> dropped", ratio,
                flagged=ratio >= threshold / FLAG)


class _Reads(dict):
    """A dict that records the keys read by ``[]`` and ``get`` (not by ``in``): what the analysis used."""

    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.read = set()

    def __getitem__(self, key):
        self.read.add(key)
        return super().__getitem__(key)

    def get(self, key, default=None):
        if key in self:
            self.read.add(key)
        return super().get(key, default)


class _Ctx:
    def __init__(self, scene, keep_all):
        self.scene, self.p, self.keep_all = scene, _Reads(scene.parameters), keep_all
        self.o = _Reads(scene.options)          # the [question] options
        self.scales, self.terms, self.options = [], [], {}

    @property
    def used(self) -> tuple:
        """Names of the parameters and options the analysis read."""
        return tuple(sorted(self.p.read | self.o.read))

    def has(self, *names):
        return all(n in self.p for n in names)

    def scale(self, name, symbol, value, unit, formula):
        self.scales.append(Scale(name, symbol, float(value), unit, formula))
        return float(value)

    def term(self, *a, **k):
        self.terms.append(Term(*a, **k))

    def require(self, model):
        from .models import get_model
        need = REQUIRED[model] + tuple(k for k in get_model(model).required if k not in REQUIRED[model])
        missing = [k for k in need if k not in self.p]
        if missing:
            raise SceneError(f"parameters: scene {self.scene.name!r} (model {model}) needs {', '.join(missing)}")

    # -- common terms
    def inertia(self, *cases):
        """Reynolds number rho l^2/(eta tau) for each (l, tau, label); the largest decides."""
        rho = self.p.get("rho", WATER_DENSITY)
        eta = self.p.get("eta", self.p.get("zeta_perp"))
        cases = [cs for cs in cases if cs[1] > 0]
        if eta is None or not cases:
            return
        ell, tau, what = max(cases, key=lambda cs: cs[0] ** 2 / cs[1])
        Re = self.scale("Reynolds number", "Re", rho * ell**2 / (eta * tau), "",
                        f"rho l^2/(eta tau), {what}" + ("" if "rho" in self.p else "; rho = 1000 kg/m^3 (water) assumed")
                        + ("" if "eta" in self.p else "; eta ~ zeta_perp"))
        if Re >= 1:
            raise SceneError(f"parameters: Reynolds number {_f(Re)} >= 1 ({what}): inertia matters and no scene "
                             f"model carries it (Sec. II B: low Reynolds number assumed)")
        if Re < DROP:
            self.terms.append(_dropped("inertia", Re, "Re"))
        else:
            self.term("inertia", "dropped", f"Re = {_f(Re)} < 1 but >= {DROP:g}: no model carries inertia", Re, True)

    def thermal(self, L, lp, what):
        r = self.scale("length over persistence length", "L/l_p", L / lp, "", f"L/l_p, {what}")
        if r < DROP:
            self.terms.append(_dropped("thermal-fluctuations", r, "L/l_p"))
        else:
            self.term("thermal-fluctuations", "dropped",
                      f"L/l_p = {_f(r)} >= {DROP:g}: thermal fluctuations matter but the review's models are "
                      f"deterministic (Sec. II A)", r, True)


# ------------------------------------------------------------------------------------ filaments
def _filament(c: _Ctx):
    s, p = c.scene, c.p
    base = s.boundary.get("base", "clamped")
    w0 = p.get("omega0", 0.0)
    if s.question == "stability":
        if not w0 > 0:
            raise SceneError("parameters.omega0: a filament stability scene is the twirling problem and needs a "
                             "motor rate omega0 > 0 (Sec. III F)")
        model = "filament.twirling"
    elif s.question == "dynamics":
        flows = [k for k in ("shear_rate", "strain_rate") if k in p]
        if w0 > 0:
            model = "filament.twirling.dynamics"
        elif flows:
            if len(flows) > 1:
                raise SceneError("parameters: give one background flow, shear_rate or strain_rate, not both")
            model = "filament.flow"
        elif base == "driven" or "omega" in p:
            model = "filament.driven"
        else:
            model = "filament.relaxation"
    else:
        raise SceneError(f"scene.question: {s.question!r} is not supported for a filament (stability: twirling; "
                         f"dynamics: relaxation, driven, twirling)")
    # the boundary conditions each model runs are its declaration (symgeom.scenes.models), checked by the plan
    c.require(model)
    L, A, zp = p["L"], p["A"], p["zeta_perp"]
    tau_b = c.scale("bend relaxation time", "tau_b", sc.tau_bend_rft(zp, L, A).value, "s",
                    "zeta_perp L^4/A (Sec. III E)")
    if "eta" in p:
        c.scale("bend relaxation time (Sec. II B estimate)", "tau_b,eta", sc.tau_bend_filament(p["eta"], L, A).value,
                "s", "eta L^4/A")
    tau_t = None
    if c.has("C", "zeta_r"):
        tau_t = c.scale("twist relaxation time", "tau_t", sc.tau_twist_rft(p["zeta_r"], L, p["C"]).value, "s",
                        "zeta_r L^2/C (Sec. III E)")
        c.scale("twist over bend time", "tau_t/tau_b", tau_t / tau_b, "", "(zeta_r L^2/C)/(zeta_perp L^4/A)")
    if "zeta_par" in p:
        c.scale("drag anisotropy", "zeta_par/zeta_perp", p["zeta_par"] / zp, "", "RFT, eq. sbhf")
    tau_fast = tau_b

    # bending: always
    c.term("bend", "kept", f"elastic restoring force -A r'''' sets tau_b = {_f(tau_b)} s", tau_b, False)

    # stretching -> inextensibility
    if "a" in p:
        r = c.scale("stretch over bend time", "tau_s/tau_b", (p["a"] / L) ** 2, "", "(a/L)^2 (Sec. II B)")
        if "Y" in p and "eta" in p:
            c.scale("stretch relaxation time", "tau_s", sc.tau_stretch_filament(p["eta"], p["Y"], L, p["a"]).value,
                    "s", "(eta/Y)(L/a)^2")
        if r >= DROP:
            raise SceneError(f"geometry.a: tau_s/tau_b = (a/L)^2 = {_f(r)} is not small: the filament is not slender "
                             f"and the inextensible rod models do not apply")
        c.term("stretching", "constraint", f"tau_s/tau_b = (a/L)^2 = {_f(r)} << 1 -> inextensible constraint "
               f"(tension Lambda as multiplier)", r, r >= DROP / FLAG)
        rft = c.scale("RFT error estimate", "1/ln(L/a)", 1 / math.log(L / p["a"]), "", "slender-body correction")
        c.term("hydrodynamic-interactions", "dropped", f"resistive force theory: error ~ 1/ln(L/a) = {_f(rft)}"
               + (f" >= {RFT_FLAG:g}: RFT is rough here" if rft >= RFT_FLAG else ""), rft, rft >= RFT_FLAG)
    else:
        c.term("stretching", "constraint", "a not given: slender filament assumed (a/L << 1), inextensible "
               "constraint (Sec. II B)", None, False)

    # twist
    from ..problems.rft_filament.scene import tip_slides
    from .models import get_model
    amp = p.get("amplitude") if "amplitude" in get_model(model).consumes else None   # the model's deflection
    forced = c.o.get("twist")                                                       # question.twist
    if model.startswith("filament.twirling"):
        if "twist" not in s.energy:
            raise SceneError("energy.terms: a twirled filament needs 'twist' (the motor drives twist, Sec. III F)")
        if forced is False:
            raise SceneError("question.twist: false is not possible for a motor-driven filament: the motor drives "
                             "the twist (Sec. III F)")
        Wr = p["zeta_r"] * w0 * L**2 / A
        wc_est = c.scale("critical rate (estimate 8.9 A/(zeta_r L^2))", "omega_c~", 8.9 * A / (p["zeta_r"] * L**2),
                         "1/s", "eq. ExOmegaCritExact")
        c.scale("writhing number", "Wr", Wr, "", "zeta_r omega0 L^2/A")
        c.scale("motor rate over critical estimate", "omega0/omega_c~", w0 / wc_est, "", "")
        c.term("twist", "kept", f"imposed by the motor: omega0 = {_f(w0)} rad/s, Wr = zeta_r omega0 L^2/A = {_f(Wr)}"
               + (f", tau_t/tau_b = {_f(tau_t / tau_b)}" if tau_t else ""), Wr, False)
        c.options["twist"] = True
        c.options["base"] = "clamped" if base == "motor" else base
    else:
        c.options["twist"] = False
        if forced is True:
            if "twist" not in s.energy or not c.has("C", "zeta_r"):
                raise SceneError("question.twist: true needs 'twist' in energy.terms and the parameters C and zeta_r "
                                 "(zeta_r is derived from eta and a)")
            c.term("twist", "kept", "question.twist = true: kept as the scene asks"
                   + (f" (tau_t/tau_b = {_f(tau_t / tau_b)})" if tau_t else ""), tau_t / tau_b if tau_t else None, False)
            c.options["twist"] = True
        elif forced is False:
            c.term("twist", "dropped", "question.twist = false: dropped as the scene asks"
                   + (" (keep-all does not override it)" if c.keep_all else ""), None, False)
        elif "twist" not in s.energy and not c.keep_all:
            c.term("twist", "dropped", "not in the scene's energy; no twist imposed", None, False)
        elif c.keep_all and c.has("C", "zeta_r"):
            c.term("twist", "kept", "keep-all: forced" + (f" (tau_t/tau_b = {_f(tau_t / tau_b)})" if tau_t else ""),
                   tau_t / tau_b if tau_t else None, False)
            c.options["twist"] = True
        else:
            coupling = (amp / L) ** 2 if amp is not None else None
            why = ("twist decouples from shape at linear order and no twist is imposed (Sec. III F)"
                   + (f"; coupling ~ (amplitude/L)^2 = {_f(coupling)}" if coupling is not None else "")
                   + (f"; tau_t/tau_b = {_f(tau_t / tau_b)}" if tau_t else "")
                   + ("" if c.has("C", "zeta_r") or not c.keep_all else "; keep-all cannot force it: C, zeta_r missing"))
            c.term("twist", "dropped", why, coupling, bool(coupling is not None and coupling >= DROP / FLAG))
        c.options["base"] = base
        c.options["tip"] = s.boundary.get("tip", "free")
        if model == "filament.relaxation" and tip_slides(base, c.options["tip"]):
            c.term("ends", "constraint", f"base {base} and tip {c.options['tip']} both pinned: an inextensible rod held "
                   "at both ends a fixed distance apart cannot straighten (a bent shape is shorter end to end than L, "
                   "by ~ int h'^2/2 ds), it would stay Euler-buckled -> the tip slides along the axis (transverse "
                   "position" + (" and direction" if c.options["tip"] == "clamped" else "") + " kept, axial position "
                   "free, no axial force)", None, False)
            c.options["tip_slides"] = True
    if model in ("filament.relaxation", "filament.twirling.dynamics") and amp is not None and amp / L >= DROP:
        c.terms.append(Term("amplitude", "kept", f"amplitude/L = {_f(amp / L)}: beyond the small-amplitude theory "
                            f"the {'decay' if model == 'filament.relaxation' else 'growth'} rate is compared with",
                            amp / L, True))
    if model == "filament.flow":
        kind = "shear_rate" if "shear_rate" in p else "strain_rate"
        rate = p[kind]
        mu_bar = c.scale("elasto-viscous number", "mu_bar", zp * rate * L**4 / A, "",
                         f"zeta_perp {kind} L^4/A: viscous stress of the flow over bending")
        c.term("background-flow", "kept", f"{'simple shear' if kind == 'shear_rate' else 'uniaxial extension'} at "
               f"{_f(rate)} 1/s; mu_bar = zeta_perp rate L^4/A = {_f(mu_bar)}", mu_bar, False)
        tau_fast = min(tau_b, 1 / rate)
        c.options["flow"] = "shear" if kind == "shear_rate" else "extension"
    if model == "filament.driven":
        Sp = c.scale("sperm number", "Sp", L * (zp * p["omega"] / A) ** 0.25, "", "L (zeta_perp omega/A)^(1/4)")
        eps = c.scale("driving amplitude over length", "amplitude/L", p["amplitude"] / L, "", "")
        if eps >= DROP:
            c.terms.append(Term("amplitude", "kept", f"amplitude/L = {_f(eps)}: beyond the small-amplitude theory "
                                f"the force is compared with", eps, True))
        tau_fast = min(tau_b, 1 / p["omega"])
        c.options["Sp"] = Sp
    c.term("viscous-drag", "kept", "resistive force theory, eq. sbhf"
           + (f", zeta_par/zeta_perp = {_f(p['zeta_par'] / zp)}" if "zeta_par" in p else ""),
           p["zeta_par"] / zp if "zeta_par" in p else None, False)
    cases = [(L, tau_fast, "l = L, tau = " + (("1/rate (flow)" if model == "filament.flow" else "1/omega (driving)")
                                              if tau_fast < tau_b else "tau_b"))]
    if model.startswith("filament.twirling") and "a" in p:
        cases.append((p["a"], 1 / w0, "l = a, tau = 1/omega0 (spinning)"))
    c.inertia(*cases)
    T = p.get("T", ROOM_TEMPERATURE)
    lp = c.scale("bend persistence length", "l_p", sc.persistence_length_filament(A, T).value, "m",
                 "A/(k_B T) (Sec. II A" + ("" if "T" in p else "; T = 300 K assumed") + ")")
    c.thermal(L, lp, "bend persistence")
    return model


# ------------------------------------------------------------------------------------ membranes
def _stretching_membrane(c: _Ctx, L, what):
    p = c.p
    if "k" in p:
        r = c.scale("stretch over bend time", "tau_s/tau_b", p["kappa"] / (p["k"] * L**2), "",
                    f"kappa/(k L^2) = (eta L/k)/(eta L^3/kappa), L = {what} (Sec. II C)")
        reason = f"tau_s/tau_b = kappa/(k L^2) = {_f(r)} << 1 -> incompressible constraint"
    else:
        r = c.scale("stretch over bend time", "tau_s/tau_b", (L_MOL / L) ** 2, "",
                    f"(l_mol/L)^2 with kappa ~ k l_mol^2, l_mol = 1 nm assumed (k not given), L = {what}")
        reason = f"tau_s/tau_b ~ (l_mol/L)^2 = {_f(r)} << 1 -> incompressible constraint (k not given)"
    if r >= DROP:
        raise SceneError(f"parameters.k: tau_s/tau_b = {_f(r)} is not small: stretching does not relax fast and "
                         f"the incompressible membrane models do not apply")
    c.term("stretching", "constraint", reason, r, r >= DROP / FLAG)


def _spontaneous(c: _Ctx, length, what):
    """Spontaneous curvature: no scene model carries it; dropped when c0 * length < DROP."""
    if "spontaneous" not in c.scene.energy:
        return
    c0 = abs(c.p.get("c0", 0.0))
    r = c.scale("spontaneous curvature ratio", f"c0 {what}", c0 * length, "", f"|c0| {what}")
    if r >= DROP:
        raise SceneError(f"parameters.c0: |c0| {what} = {_f(r)} >= {DROP:g}: spontaneous curvature matters and no "
                         f"scene model carries it")
    c.terms.append(_dropped("spontaneous", r, f"|c0| {what}"))


def _membrane_thermal(c: _Ctx, L):
    T = c.p.get("T", ROOM_TEMPERATURE)
    lp = sc.persistence_length_membrane(c.p["kappa"], L_MOL, T).value
    c.scale("membrane persistence length", "l_p", lp, "m",
            "l_mol exp(2 pi kappa/(k_B T)), l_mol = 1 nm (Sec. II A" + ("" if "T" in c.p else "; T = 300 K assumed") + ")")
    c.thermal(L, lp, "membrane persistence")


def _tube(c: _Ctx):
    s, p = c.scene, c.p
    if s.question == "equilibrium":
        model = "tube.tether"
        c.require(model)
        if not p["gamma"] > 0:
            raise SceneError(f"parameters.gamma: a tether needs a positive tension, got {p['gamma']:g} N/m")
        R = c.scale("tether radius", "R", math.sqrt(p["kappa"] / (2 * p["gamma"])), "m", "sqrt(kappa/(2 gamma))")
        c.scale("tether force", "F", 2 * math.pi * math.sqrt(2 * p["kappa"] * p["gamma"]), "N",
                "2 pi sqrt(2 kappa gamma) = 4 pi gamma R (eq. Ftether printed 4 pi gamma)")
        c.term("bend", "kept", f"bending stress balances the tension at R = {_f(R)} m", None, False)
        c.term("tension", "kept", f"gamma = {_f(p['gamma'])} N/m from the vesicle reservoir", p["gamma"], False)
        if "p" in p and "p" in s.given:
            r = abs(p["p"]) * R / p["gamma"]
            c.terms.append(_dropped("pressure", r, "|p| R/gamma"))
        else:
            c.term("pressure", "dropped", "pressure jump disregarded: the reservoir vesicle is large (Sec. IV B)",
                   None, False)
        c.term("stretching", "constraint", "tension fixed by the reservoir (gamma = -p_2d constant)", None, False)
        return model
    if s.question != "stability":
        raise SceneError(f"scene.question: {s.question!r} is not supported for a tube (stability: pearling/buckling; "
                         f"equilibrium: tether)")
    if "pbar" not in p:
        raise SceneError("parameters: a tube stability scene needs one of p, pbar or gamma (with a and kappa)")
    pbar = p["pbar"]
    model = "tube.pearling" if pbar >= 0 else "tube.buckling"
    c.require(model)
    a, kappa, eta, mu = p["a"], p["kappa"], p["eta"], p["eta_s"]
    c.scale("dimensionless pressure", "pbar", pbar, "", "p a^3/kappa")
    c.scale("tension", "gamma", p.get("gamma", pbar * kappa / a**2 + kappa / (2 * a**2)), "N/m",
            "p a + kappa/(2 a^2) (eq. gispk, dimensions restored)")
    crit = 1.0 if pbar >= 0 else -2 * (1 + math.sqrt(2))
    c.scale("pressure over threshold", "pbar/pbar_c", pbar / crit, "",
            "pearling pbar_c = 1; buckling pbar_c = -2(1+sqrt 2) (Sec. IV E)")
    lsd = c.scale("Saffman-Delbrueck length", "l_SD", sc.saffman_delbruck_length(mu, eta).value, "m", "eta_s/eta")
    r = c.scale("l_SD over radius", "l_SD/a", lsd / a, "", "surface viscosity dominates when l_SD q > 1, q ~ 1/a")
    tau_mu = c.scale("bend time (surface viscosity)", "tau_b,mu", sc.tau_bend_membrane_surface(mu, a, kappa).value,
                     "s", "eta_s a^2/kappa")
    tau_eta = c.scale("bend time (solvent)", "tau_b,eta", sc.tau_bend_membrane(eta, a, kappa).value, "s",
                      "eta a^3/kappa")
    if r >= DROP or c.keep_all:
        c.term("bend", "kept", f"kappa sets the rate scale kappa/(eta_s a^2) = {_f(1 / tau_mu)} 1/s", None, False)
    else:
        c.term("bend", "kept", f"kappa sets the rate scale kappa/(eta a^3) = {_f(1 / tau_eta)} 1/s", None, False)
    b_crit = -2 * (1 + math.sqrt(2))
    if pbar > 1 or pbar < b_crit:
        c.term("tension", "kept", f"pbar = {_f(pbar)} drives the {'pearling' if pbar > 1 else 'buckling'} instability "
               f"(threshold {_f(crit)})", pbar, False)
    else:
        c.term("tension", "kept", f"pbar = {_f(pbar)} lies between the buckling threshold {_f(b_crit)} and the "
               f"pearling threshold 1: the straight tube is linearly stable (Sec. IV E)", pbar, False)
    c.term("pressure", "kept", "enters through gamma and the Laplace balance (eq. gispk)", None, False)
    _stretching_membrane(c, a, "a")
    _spontaneous(c, a, "a")
    if r >= DROP or c.keep_all:
        c.term("membrane-viscosity", "kept", f"l_SD/a = {_f(r)}" + (" >= 0.1" if r >= DROP else ", keep-all: forced"),
               r, False)
        c.options["membrane_viscosity"] = True
    else:
        c.terms.append(_dropped("membrane-viscosity", r, "l_SD/a"))
        c.options["membrane_viscosity"] = False
    c.term("solvent-viscosity", "kept", f"a/l_SD = {_f(1 / r)}; kept at any l_SD/a: Lambda -> 0 as q -> 0 makes the "
           "solvent set the long-wave rate (Sec. IV E)", 1 / r, False)
    c.options["pbar"] = pbar
    c.options["regime"] = ("pearling" if pbar > 1 else "buckling" if pbar < -2 * (1 + math.sqrt(2)) else "stable")
    if "q_range" not in c.o:
        disc = pbar * pbar + 4 * pbar - 4
        x_hi = math.sqrt(max((-pbar + math.sqrt(disc)) / 2, 0.0)) if disc >= 0 else 0.0
        c.options["q_range"] = (1e-3, max(3.0, 1.5 * x_hi))
    c.inertia((a, min(tau_mu, tau_eta), "l = a, tau = fastest bending time"))
    _membrane_thermal(c, a)
    return model


def _flat(c: _Ctx):
    s, p = c.scene, c.p
    if s.question == "stability":
        model = "membrane.ripple"
    elif s.question == "dynamics":
        model = "membrane.flat.dynamics"
    else:
        raise SceneError("scene.question: 'equilibrium' is not supported for a flat membrane (the flat state is "
                         "the equilibrium); ask 'stability' or 'dynamics'")
    c.require(model)
    kappa, eta = p["kappa"], p["eta"]
    if "q" in c.o:
        qs = c.o["q"]
    elif "L" in p:
        m = int(c.o.get("modes", 8)) if model == "membrane.ripple" else 4
        qs = tuple(2 * math.pi * k / p["L"] for k in range(1, m + 1))
    else:
        raise SceneError("question.q: give the wavenumbers (question.q) or the box size (geometry.L)")
    qmin, qmax = min(qs), max(qs)
    Lbox = p.get("L", 2 * math.pi / qmin)
    tau_b = c.scale("ripple relaxation time (largest wavelength)", "tau_b", 4 * eta / (kappa * qmin**3), "s",
                    "4 eta/(kappa q^3) (eq. bendrelaxtime with the factor 4 of Sec. IV D)")
    c.scale("ripple relaxation time (shortest wavelength)", "tau_b,min", 4 * eta / (kappa * qmax**3), "s",
            "4 eta/(kappa q_max^3)")
    c.term("bend", "kept", f"-kappa q^4 h sets tau_b = {_f(tau_b)} s at q = {_f(qmin)} 1/m", None, False)
    gamma = p.get("gamma", 0.0)
    if "tension" not in s.energy or gamma == 0:
        c.term("tension", "dropped", "no tension in the scene (gamma = 0 or 'tension' not in [energy])", 0.0, False)
        c.options["tension"] = False
    else:
        r = c.scale("tension over bending", "gamma/(kappa q^2)", gamma / (kappa * qmin**2), "",
                    "at the smallest q; crossover length sqrt(kappa/gamma)")
        c.scale("tension length", "sqrt(kappa/gamma)", math.sqrt(kappa / gamma), "m", "")
        if r >= DROP or c.keep_all:
            c.term("tension", "kept", f"gamma/(kappa q^2) = {_f(r)}" + (" >= 0.1" if r >= DROP else ", keep-all: forced"),
                   r, False)
            c.options["tension"] = True
        else:
            c.terms.append(_dropped("tension", r, "gamma/(kappa q^2)"))
            c.options["tension"] = False
    _stretching_membrane(c, Lbox, "box" if "L" in p else "2 pi/q_min")
    _spontaneous(c, 1 / qmin, "/q_min")
    if "eta_s" in p:
        r = c.scale("l_SD q", "l_SD q", p["eta_s"] / eta * qmax, "", "at the largest q")
        c.term("membrane-viscosity", "dropped", f"l_SD q = {_f(r)}, but with no tangential flow at linear order it "
               f"does not enter (Sec. IV D)", r, False)
    c.term("solvent-viscosity", "kept", "the normal stress jump -4 eta q hdot (Sec. IV D)", None, False)
    c.inertia((1 / qmax, 4 * eta / (kappa * qmax**3), "l = 1/q_max, tau = 4 eta/(kappa q_max^3)"))
    _membrane_thermal(c, Lbox)
    return model


def analyse(scene, *, keep_all: bool = False):
    """(model id, terms, scales, options, used) of ``scene`` (see the module docstring for the rules);
    ``used`` names the parameters and [question] options the analysis read."""
    c = _Ctx(scene, keep_all)
    model = {"filament": _filament, "tube": _tube, "flat-membrane": _flat}[scene.object](c)
    return model, tuple(c.terms), tuple(c.scales), c.options, c.used
