"""``symgeom generate [--out DIR] [--check] [--only NAME ...] [--list]``.

Writes every module of the catalogue (:mod:`symgeom.codegen.catalog`) into ``generated/``
atomically; with ``--check`` writes nothing and exits 1 naming the stale files if regeneration
would change anything.
"""

from __future__ import annotations

import sys
import time


def add_arguments(p):
    p.add_argument("--out", metavar="DIR", help="target directory (default: the repository's generated/)")
    p.add_argument("--check", action="store_true",
                   help="write nothing; exit 1 naming the files that are missing or would change")
    p.add_argument("--only", nargs="+", metavar="NAME", help="generate only these catalogue modules")
    p.add_argument("--list", action="store_true", help="list the catalogue and exit")


def main(args) -> int:
    from ..errors import SymgeomError
    from .catalog import entries
    from .render import default_out_dir, generate

    if args.list:
        for e in entries():
            print(e.name)
        return 0
    out = args.out or default_out_dir()
    t0 = time.perf_counter()
    try:
        res = generate(out, check=args.check, only=args.only)
    except SymgeomError as e:
        print(f"symgeom generate: {e}", file=sys.stderr)
        return 2
    dt = time.perf_counter() - t0
    if args.check:
        if res.stale:
            import sympy
            print(f"symgeom generate --check: stale in {res.out_dir}: {', '.join(res.stale)} "
                  f"(regenerate with `symgeom generate`; this environment has SymPy {sympy.__version__})",
                  file=sys.stderr)
            return 1
        print(f"symgeom generate --check: {len(res.unchanged)} files fresh in {res.out_dir} ({dt:.1f} s)")
        return 0
    print(f"symgeom generate: wrote {len(res.written)} file(s), {len(res.unchanged)} unchanged, "
          f"in {res.out_dir} ({dt:.1f} s)")
    for w in res.written:
        print(f"  {w}")
    return 0
