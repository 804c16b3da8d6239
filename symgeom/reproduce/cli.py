"""``symgeom reproduce``.

Until the reproduce layer (issue: linearization and the worked problems) lands, this runs the
identity catalogue (``symgeom verify``), as the README says.
"""

from __future__ import annotations


def add_arguments(p):
    p.add_argument("--json", action="store_true", help="print JSON")


def main(args) -> int:
    from ..verify import cli as vcli

    class A:
        json = args.json
        chart = None
        identity = None
        list = False
    return vcli.main(A)
