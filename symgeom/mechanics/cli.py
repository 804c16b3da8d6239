"""``symgeom derive membrane --energy NAME|EXPR --chart NAME [--latex]`` (and ``derive rod ...``).

``derive membrane`` prints Guven's stress F^a = M^ab t_b + lambda^a n and the force per area
f = f^a t_a + f_n n of an energy density on a chart, simplified for display.  The energy is a
built-in name (helfrich, soap, spontaneous, stretching, tether) or an expression in H, K (mean and
Gaussian curvature), the placeholders g_11, g_12, g_22, K_11, K_12, K_22 and symbols declared
with ``--param``/``--field``.

``derive rod`` is provided by :mod:`symgeom.mechanics.rod_cli` when that module is installed
(it must define ``add_arguments(parser)`` and ``main(args)``).
"""

from __future__ import annotations

import importlib
import sys

ROD_MODULE = "symgeom.mechanics.rod_cli"


def _rod_module():
    try:
        return importlib.import_module(ROD_MODULE)
    except ModuleNotFoundError as e:
        if e.name == ROD_MODULE:
            return None
        raise


def add_arguments(p):
    sub = p.add_subparsers(dest="what", metavar="WHAT")
    m = sub.add_parser("membrane", help="Guven stress and force per area of a membrane energy on a chart",
                       description=__doc__.splitlines()[0])
    m.add_argument("--energy", default="helfrich",
                   help="helfrich, soap, spontaneous, stretching, tether, or an expression in H, K, g_ab, K_ab")
    m.add_argument("--chart", default="monge", help="chart name (symgeom verify --list shows them)")
    m.add_argument("--param", action="append", default=[], help="declare a parameter of an expression energy")
    m.add_argument("--field", action="append", default=[], help="declare a field of an expression energy")
    m.add_argument("--latex", action="store_true", help="print LaTeX")
    m.add_argument("--cartesian", action="store_true", help="also print the Cartesian components of F^a and f")
    rod = _rod_module()
    if rod is not None:
        r = sub.add_parser("rod", help="rod (filament) mechanics")
        rod.add_arguments(r)


def _energy(args):
    from . import energies as en
    if args.energy in en.BUILTINS:
        if args.param or args.field:
            raise en.EnergyError(f"--param/--field apply to expression energies, not to the built-in {args.energy!r}")
        return en.get(args.energy)
    from ..parsing import symbol_name
    for kind, names in (("param", args.param), ("field", args.field)):
        for n in names:
            symbol_name(n, f"--{kind} {n!r}")
    if args.energy.isidentifier() and args.energy not in en.text_namespace(args.field, args.param):
        raise en.EnergyError(f"unknown energy {args.energy!r}; built-ins: {', '.join(en.BUILTINS)} (or an expression "
                             f"in H, K, g_ab, K_ab with --param/--field declarations)")
    dens = en.parse_density(args.energy, args.field, args.param, what="--energy",
                            hint=" (declare it with --param {name}, or --field {name} for a function on the surface)")
    return en.Energy(dens, fields=tuple(args.field), parameters=tuple(args.param), name="custom",
                     formula=args.energy)


def _show(expr, latex):
    import sympy as sp
    from ..algebra import clear_inverses, reduce_roots
    from ..jets import RootSymbol
    e = expr
    try:
        e = reduce_roots(clear_inverses(e))
        e = e.xreplace({w: sp.sqrt(w.square) for w in e.free_symbols if isinstance(w, RootSymbol)})
        e = sp.factor(sp.cancel(e))
    except Exception:  # noqa: BLE001 - display only
        pass
    return sp.latex(e) if latex else sp.sstr(e)


def membrane(args) -> int:
    from ..errors import SymgeomError
    from ..geometry import charts
    from .membrane import MembraneMechanics
    try:
        E = _energy(args)
        S = charts.get(args.chart)
        M = MembraneMechanics(S, E)
        M.force_frame
    except SymgeomError as e:
        print(f"symgeom derive membrane: {e}", file=sys.stderr)
        return 2
    L = args.latex
    dens = E.formula or _show(E.density, L)
    out = [f"# energy {E.name}: E = {dens}", f"# chart {S.name}: r = {list(S.position)}, "
           f"coordinates {S.coords}; t_a = d_a r, n = t_1 x t_2 / |t_1 x t_2|",
           "# stress F^a = M^ab t_b + lambda^a n (M^ab = T^ab + E^ag K_g^b, lambda^a = -nabla_b E^ab)"]
    for a in range(2):
        for b in range(2):
            out.append(f"M^{a + 1}{b + 1} = {_show(M.M[a, b], L)}")
    for a in range(2):
        out.append(f"lambda^{a + 1} = {_show(M.lam[a], L)}")
    f = M.force
    out.append("# force per area f = nabla_a F^a = f^a t_a + f_n n")
    out.append(f"f_n = {_show(f.normal, L)}")
    for a in range(2):
        out.append(f"f^{a + 1} = {_show(f.tangential[a], L)}")
    if args.cartesian:
        for a in range(2):
            out.append(f"F^{a + 1} = {[_show(c, L) for c in M.stress[a]]}")
        out.append(f"f = {[_show(c, L) for c in f.vector]}")
    print("\n".join(out))
    return 0


def main(args) -> int:
    what = getattr(args, "what", None)
    if what == "membrane":
        return membrane(args)
    if what == "rod":
        rod = _rod_module()
        if rod is None:  # pragma: no cover - the subparser exists only when the module does
            print("symgeom derive rod: not available in this version", file=sys.stderr)
            return 2
        return int(rod.main(args) or 0)
    extra = "" if _rod_module() is not None else " (rod: not available in this version)"
    print(f"usage: symgeom derive {{membrane{', rod' if not extra else ''}}} ...{extra}", file=sys.stderr)
    return 2
