"""The scene object ``compressed-rod``: an elastic rod under an axial compressive end load.

A scene file with ``object = "compressed-rod"`` and ``question = "stability"`` describes a straight,
inextensible rod of length L and bending modulus A, its two ends (``[boundary] base`` at s = 0 and
``tip`` at s = L, each clamped, hinged or free) and, optionally, the compressive end load P.  Its
analysis (:func:`analyse_compressed_rod`) reports the Euler load P_E = pi^2 A/L^2 and P/P_E, decides
the terms (bending and the end load kept, stretching a constraint, thermal fluctuations dropped
when L/l_p is small) and picks the model ``euler_buckling.critical_load``
(:mod:`symgeom_euler_buckling.scene`), which finds the critical load of the scene's end pair in the
generated kernel.

Examples
--------
>>> COMPRESSED_ROD.questions, COMPRESSED_ROD.boundary["base"]
(('stability',), ('clamped', 'hinged', 'free'))
>>> sorted(k for k in COMPRESSED_ROD.parameters if k not in ("eta", "rho", "T"))
['A', 'L', 'P', 'a']
"""

from __future__ import annotations

import math

from symgeom.errors import SceneError
from symgeom.mechanics.scales import persistence_length_filament
from symgeom.sceneobject import DROP, FLAG, ROOM_TEMPERATURE, PlanContext, SceneObject, format_ratio
from symgeom.units import Dim

__all__ = ["OBJECT", "MODEL", "ENDS", "COMPRESSED_ROD", "analyse_compressed_rod", "euler_load"]

#: the value of ``scene.object``
OBJECT = "compressed-rod"
#: the model the analysis picks
MODEL = "euler_buckling.critical_load"
#: what an end may be (the ends of symgeom_euler_buckling.derivation.END_TYPES)
ENDS = ("clamped", "hinged", "free")

_LENGTH = Dim.of(length=1)
_FORCE = Dim.of(mass=1, length=1, time=-2)
_BENDING = _FORCE * _LENGTH ** 2                    # J m = N m^2


def euler_load(A: float, L: float) -> float:
    """The Euler load pi^2 A/L^2 (N) of a rod with hinged ends, the scale of every critical load."""
    return math.pi**2 * A / L**2


def analyse_compressed_rod(c: PlanContext) -> str:
    """The scale analysis of a compressed-rod scene and its model.

    Scales: the Euler load P_E = pi^2 A/L^2, P/P_E (with a load), (a/L)^2 (with a radius), the
    persistence length A/(k_B T) and L/l_p.  Terms: ``bend`` and ``end-load`` kept; ``stretching``
    a constraint (inextensible rod: the axial strain at the Euler load is ~ (a/L)^2, an error when
    that is not small); ``thermal-fluctuations`` dropped below L/l_p = 0.1 (flagged above).
    """
    s, p = c.scene, c.p
    if s.question != "stability":
        raise SceneError(f"scene.question: {s.question!r} is not supported for a {OBJECT} (stability: the critical "
                         "end load)")
    c.require(MODEL)
    L, A = p["L"], p["A"]
    base, tip = s.boundary.get("base", "clamped"), s.boundary.get("tip", "free")
    P_E = c.scale("Euler load", "P_E", euler_load(A, L), "N", "pi^2 A/L^2 (hinged-hinged critical load)")
    c.term("bend", "kept", f"bending stiffness A resists the bent shape: P_E = pi^2 A/L^2 = {format_ratio(P_E)} N",
           None, False)
    if "P" in p:
        r = c.scale("load over Euler load", "P/P_E", p["P"] / P_E, "", "P L^2/(pi^2 A)")
        c.term("end-load", "kept", f"axial compression P = {format_ratio(p['P'])} N, P/P_E = {format_ratio(r)}; "
               f"compared with the critical load of the {base}-{tip} ends", r, False)
    else:
        c.term("end-load", "kept", "no load P given: the critical load of the "
               f"{base}-{tip} ends is computed, stability needs parameters.P", None, False)
    if "a" in p:
        r = c.scale("slenderness squared", "(a/L)^2", (p["a"] / L) ** 2, "",
                    "~ axial strain at the Euler load (pi^2 a^2/(4 L^2) for a solid rod, A = Y pi a^4/4)")
        if r >= DROP:
            raise SceneError(f"geometry.a: (a/L)^2 = {format_ratio(r)} is not small: the rod is not slender and the "
                             "inextensible rod theory of the Euler load does not apply")
        c.term("stretching", "constraint", f"(a/L)^2 = {format_ratio(r)} << 1 -> inextensible (axial shortening and "
               "shear corrections to P_c are of this order)", r, r >= DROP / FLAG)
    else:
        c.term("stretching", "constraint", "a not given: slender rod assumed, inextensible", None, False)
    T = p.get("T", ROOM_TEMPERATURE)
    lp = c.scale("bend persistence length", "l_p", persistence_length_filament(A, T).value, "m",
                 "A/(k_B T)" + ("" if "T" in p else "; T = 300 K assumed"))
    c.thermal(L, lp, "bend persistence")
    c.options["base"], c.options["tip"] = base, tip
    return MODEL


COMPRESSED_ROD = SceneObject(
    OBJECT,
    parameters={
        "L": (_LENGTH, "+", "rod length"),
        "a": (_LENGTH, "+", "rod radius (slenderness check)"),
        "A": (_BENDING, "+", "bending modulus"),
        "P": (_FORCE, "0+", "compressive axial end load"),
    },
    analyse=analyse_compressed_rod,
    options={"stability": {"points": "int", "load_range": "range"}},
    boundary={"base": ENDS, "tip": ENDS},
    boundary_defaults={"base": "clamped", "tip": "free"},
    base_states=("straight",),
    energy_terms=("bend",),
    description="an inextensible elastic rod under an axial compressive end load (Euler buckling)",
)
"""The scene object ``compressed-rod``."""
