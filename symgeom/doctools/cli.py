"""``symgeom docs``: the API reference, the review's figures and the documentation checks.

* ``symgeom docs api [--out docs/api] [--check]`` -- write (or, with ``--check``, compare: exit 1
  listing stale pages) the API reference generated from the docstrings;
* ``symgeom docs figures [--out docs/figures] [--only NAME ...]`` -- redraw the review's figures
  (needs matplotlib, the ``plot`` extra; exit 2 with a message if missing);
* ``symgeom docs check [--root .]`` -- every relative link and anchor of docs/*.md, README.md,
  derivations/README.md and the Markdown cells of the notebooks derivations/NN_*.py resolves, every
  quoted ``symgeom ...`` command parses and names only identities, charts, scenes, ... that exist,
  and every quoted repository path exists (exit 1 listing the problems).

Paths are relative to the current directory (run from the repository root).
"""

from __future__ import annotations

import sys

__all__ = ["add_arguments", "main"]


def add_arguments(p):
    sub = p.add_subparsers(dest="docs_command", metavar="WHAT")
    a = sub.add_parser("api", help="write the API reference (docs/api) from the numpydoc docstrings")
    a.add_argument("--out", metavar="DIR", default="docs/api", help="target directory (default docs/api)")
    a.add_argument("--check", action="store_true", help="write nothing; exit 1 listing stale pages")
    f = sub.add_parser("figures", help="redraw the registered problems' figures (needs matplotlib)")
    f.add_argument("--out", metavar="DIR", default="docs/figures", help="target directory (default docs/figures)")
    from .figures import figure_names
    names = figure_names()
    f.add_argument("--only", nargs="+", metavar="NAME", choices=names, help=f"only these ({', '.join(names)})")
    c = sub.add_parser("check", help="check the links, anchors, quoted commands and paths of the docs and notebooks")
    c.add_argument("--root", metavar="DIR", default=".", help="repository root (default .)")


def main(args) -> int:
    from . import DocsError
    what = getattr(args, "docs_command", None)
    if what is None:
        print("symgeom docs: choose one of api, figures, check (symgeom docs --help)", file=sys.stderr)
        return 2
    try:
        if what == "api":
            from . import api
            pages = api.build()
            if args.check:
                stale = api.check(args.out, pages)
                for s in stale:
                    print(s)
                if stale:
                    print(f"symgeom docs api --check: {len(stale)} stale page(s); run `symgeom docs api`",
                          file=sys.stderr)
                    return 1
                print(f"symgeom docs api --check: {len(pages)} pages fresh in {args.out}")
                return 0
            changed = api.write(args.out, pages)
            print(f"symgeom docs api: {len(pages)} pages in {args.out}, {len(changed)} written or removed")
            untracked = api.untracked_modules()
            if untracked:
                print("symgeom docs api: warning: pages of modules git does not track (stale in a clean clone "
                      "unless committed with them): " + ", ".join(untracked), file=sys.stderr)
            return 0
        if what == "figures":
            from . import figures
            paths = figures.write_figures(args.out, args.only)
            print("figures: " + ", ".join(str(p) for p in paths))
            return 0
        if what == "check":
            from . import links
            files = links.markdown_files(args.root)
            prose = links.markdown_files(args.root, include_api=False)
            problems = (links.check_links(files) + links.check_commands(prose)
                        + links.check_paths(prose, args.root))
            for pr in problems:
                print(pr)
            print(f"symgeom docs check: {len(files)} files, {len(problems)} problem(s)")
            return 1 if problems else 0
    except DocsError as e:
        print(e, file=sys.stderr)
        return 2
    return 2  # pragma: no cover
