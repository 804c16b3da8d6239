"""``symgeom audit``: run every check of the equation ledger and print it (or write docs/audit.md)."""

from __future__ import annotations

import json
import sys
import time


def add_arguments(p):
    p.add_argument("--json", action="store_true", help='print {"entries": [...], "summary": {...}, "total_seconds"}')
    p.add_argument("--section", default=None, help="only this section (e.g. 'II', 'IV A', 'App. B')")
    p.add_argument("--write", metavar="PATH", default=None, help="write the Markdown report (e.g. docs/audit.md)")
    p.add_argument("--thorough", action="store_true",
                   help="run registered identities on all their charts (slow) instead of the cheapest one")
    p.add_argument("--status", default=None, help="print only entries with this status")


def main(args) -> int:
    from . import ledger, report

    t0 = time.perf_counter()
    rows = ledger.run(section=args.section, thorough=args.thorough)
    seconds = time.perf_counter() - t0
    summary = ledger.summary(rows)
    shown = [r for r in rows if not args.status or r.status == args.status]
    if args.write:
        with open(args.write, "w") as fh:
            fh.write(report.markdown(rows, summary, seconds))
    if args.json:
        json.dump({"entries": [r.as_dict() for r in shown], "summary": summary, "total_seconds": round(seconds, 2)},
                  sys.stdout, indent=1, ensure_ascii=False)
        print()
    else:
        print(report.text_table(shown, summary, seconds))
        if args.write:
            print(f"wrote {args.write}")
    return 0
