"""Render module specs through the jinja2 templates and write them atomically.

Templates live in ``symgeom/codegen/templates`` (package data) and only lay the module out; every
expression is printed beforehand by :class:`~symgeom.codegen.printer.NumPyCodePrinter` from the
common-subexpression elimination over all outputs of a function (:func:`~symgeom.codegen.printer.cse`).
Rendering is a pure function of the spec, so regeneration is byte-identical across runs and hash
seeds.  Files are written through a temporary file in the target directory and ``os.replace``;
:func:`write_atomic` refuses paths outside the target directory and directories that are not
writable (:class:`WriteError`); :func:`generate` never writes into an installed package
(site-packages).


Examples
--------
>>> import sympy as sp
>>> from symgeom.codegen.spec import FunctionSpec, Input, ModuleSpec, Output
>>> a = sp.Symbol('a')
>>> m = ModuleSpec('demo', 'Demo.', (FunctionSpec('sq', (Input('a', a),), (Output('b', a**2),),
...                                            summary='Square.', equation='none'),))
>>> text = render_module(m)
>>> 'b = ' not in text and 'a*a' in text and 'import sympy' not in text
True
"""

from __future__ import annotations

import os
import textwrap
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import sympy as sp

from .._version import __version__
from ..errors import SymgeomError
from .fast import loop_names
from .printer import NumPyCodePrinter, count_flops, cse
from .spec import FunctionSpec, ModuleSpec

__all__ = ["WriteError", "render_module", "render_package_init", "write_atomic", "function_context",
           "flops_of", "Outcome", "generate", "default_out_dir"]


class WriteError(SymgeomError, OSError):
    """Refused or failed to write a generated file (outside the target directory, not writable)."""


@lru_cache(maxsize=None)
def _environment():
    import jinja2
    return jinja2.Environment(
        loader=jinja2.PackageLoader("symgeom.codegen", "templates"),
        undefined=jinja2.StrictUndefined,
        autoescape=False,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )


def _example_values(f: FunctionSpec) -> dict:
    vals = {}
    for k, i in enumerate(f.inputs):
        if i.role == "parameter":
            vals[i.name] = sp.Rational(3 + k % 3, 2)
        else:
            vals[i.name] = sp.Rational((-1) ** k * (k % 5 + 1), 10) + (1 if i.name in ("rho",) else 0)
    return vals


def _evaluate(f: FunctionSpec, values: dict, dps: int = 30):
    P = f.prepared
    reps = {sp.Symbol(n): sp.Float(v, dps) for n, v in values.items()}
    for n, e in P.derived:
        reps[sp.Symbol(n)] = sp.N(e.xreplace(reps), dps)
    return [sp.N(e.xreplace(reps), dps) for e in P.outputs]


def _wrap_call(head: str, args: list, tail: str) -> list:
    lines, cur = [], head
    for k, a in enumerate(args):
        piece = a + (", " if k < len(args) - 1 else "")
        if len(cur) + len(piece) > 88:
            lines.append(cur.rstrip())
            cur = "...     "
        cur += piece
    lines.append(cur + tail)
    return lines


def _wrap(text: str, indent: int, first: int | None = None, width: int = 96) -> str:
    """Wrap ``text`` at ``width`` with ``indent`` spaces (``first`` for the first line)."""
    pre = " " * indent
    first_pre = pre if first is None else " " * first
    return textwrap.fill(text, width=width, initial_indent=first_pre, subsequent_indent=pre,
                         break_long_words=False, break_on_hyphens=False)


def flops_of(lines, results) -> dict:
    total = {}
    for _, e in list(lines) + list(results):
        for k, v in count_flops(e).items():
            total[k] = total.get(k, 0) + v
    return total


def function_context(f: FunctionSpec, *, fast: bool = True) -> dict:
    """Everything the template needs for one function (printed lines, docs, example)."""
    printer = NumPyCodePrinter()
    P = f.prepared
    reps, reduced = cse(P.outputs)
    reps = [(s, P.reduce_powers(e)) for s, e in reps]
    reduced = [P.reduce_powers(e) for e in reduced]
    lines_expr = list(P.derived) + [(s.name, e) for s, e in reps]
    lines = [(n, printer.doprint(e)) for n, e in lines_expr]
    input_names = {i.name for i in f.inputs}
    results = []
    for o, e in zip(f.outputs, reduced):
        copy = bool(e.is_Symbol and e.name in input_names) or e.is_number
        results.append((o.name, printer.doprint(e), copy))
    fl = flops_of(lines_expr, list(zip([o.name for o in f.outputs], reduced)))
    flops_text = ("flops per point: " + ", ".join(f"{k} {v}" for k, v in fl.items()) +
                  f"; total {sum(fl.values())}; {len(reps)} common subexpressions")
    vals = _example_values(f)
    exact = _evaluate(f, vals)
    args = [f"{n}={float(v)!r}" for n, v in vals.items()]
    if f.tuple_name:
        call = _wrap_call(f"round(float({f.name}(", args, f").{f.outputs[0].name}), 10)")
    else:
        call = _wrap_call(f"round(float({f.name}(", args, ")), 10)")
    value = repr(round(float(sp.re(exact[0])), 10))
    head = _wrap(" " * 7 + f.summary, 4, first=0).lstrip()
    more = f"Review eq. ({f.equation})." + (f" {f.notes}" if f.notes else "")
    doc_head = head + "\n\n" + _wrap(more, 4)
    listing = f"{f.name}\n" + _wrap(f"{f.summary} Eq. ({f.equation})." +
                                   (f" ``{f.name}_fast``: the numba loop." if fast else ""), 4)
    return {
        "name": f.name,
        "kind": f.kind,
        "summary": f.summary,
        "equation": f.equation,
        "notes": f.notes,
        "tuple_name": f.tuple_name,
        "inputs": [{"name": i.name, "role": i.role, "units": i.units, "description": i.description or i.name}
                   for i in f.inputs],
        "outputs": [{"name": o.name, "units": o.units, "description": o.description or o.name}
                    for o in f.outputs],
        "lines": lines,
        "results": results,
        "flops": fl,
        "flops_text": flops_text,
        "signature": None,  # filled by render_module (depends on the template)
        "fast": fast,
        "loop": loop_names([i.name for i in f.inputs], [o.name for o in f.outputs],
                           [i.name for i in f.inputs if i.role == "parameter"]),
        "example_call": "\n    ".join(call),
        "example_value": value,
        "doc_head": doc_head,
        "list_text": listing,
    }


def render_module(m: ModuleSpec) -> str:
    """The text of generated module ``m`` (memoised: rendering is a pure function of the spec)."""
    if not isinstance(m, ModuleSpec):
        raise TypeError(f"render_module needs a ModuleSpec, got {type(m).__name__}")
    return _render(m)


@lru_cache(maxsize=16)
def _render(m: ModuleSpec) -> str:
    env = _environment()
    template = env.get_template(m.template)
    funcs = []
    for f in m.functions:
        ctx = function_context(f, fast=m.fast)
        ctx["signature"] = f.signature(m.template)
        funcs.append(ctx)
    return template.render(
        symgeom_version=__version__,
        sympy_version=sp.__version__,
        template=m.template,
        signature=m.signature(),
        summary=m.summary,
        description=_wrap(m.description, 0),
        review=_wrap("Review: T. R. Powers, Rev. Mod. Phys. 82, 1607 (2010)" +
                     (f", {m.section}" if m.section else "") + ".", 0),
        functions=funcs,
        data={k: [repr(x) for x in v] for k, v in m.data},
    )


def render_package_init(modules) -> str:
    """``generated/__init__.py``: the package ``symgeom.generated`` (its docstring lists ``modules``)."""
    env = _environment()
    return env.get_template("package_init.j2").render(
        symgeom_version=__version__, sympy_version=sp.__version__, template="package_init.j2",
        modules=[{"name": m.name, "summary": m.summary} for m in modules])


def _resolve_target(root, relname) -> tuple[Path, Path]:
    root = Path(root).resolve()
    target = (root / relname).resolve()
    if os.path.commonpath([str(root), str(target)]) != str(root) or target == root:
        raise WriteError(f"refusing to write {target}: it is outside the target directory {root}")
    return root, target


def write_atomic(root, relname: str, text: str) -> Path:
    """Write ``text`` to ``root/relname`` through a temporary file and ``os.replace``.

    Raises
    ------
    WriteError
        If the path leaves ``root``, ``root`` is not a directory that can be created, or it is not
        writable.
    """
    root, target = _resolve_target(root, relname)
    if not root.exists():
        ancestor = root.parent
        while not ancestor.exists() and ancestor != ancestor.parent:
            ancestor = ancestor.parent
        if not os.access(ancestor, os.W_OK):
            raise WriteError(f"cannot create the target directory {root}: {ancestor} is not writable")
        try:
            root.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise WriteError(f"cannot create the target directory {root}: {e.strerror or e}") from e
    if not root.is_dir():
        raise WriteError(f"target {root} is not a directory")
    if not os.access(root, os.W_OK | os.X_OK):
        raise WriteError(f"target directory {root} is not writable")
    from ..atomic import write_text

    try:
        return write_text(target, text, fsync=True)
    except OSError as e:
        raise WriteError(f"cannot write {target}: {e.strerror or e}") from e


@dataclass(frozen=True)
class Outcome:
    """Result of :func:`generate`: files ``written`` (or that would be) and ``stale`` ones."""

    out_dir: str
    written: tuple
    unchanged: tuple
    stale: tuple

    @property
    def fresh(self) -> bool:
        return not self.stale


def default_out_dir() -> Path:
    """Where ``symgeom generate`` writes by default.

    The checkout's ``generated/`` when ``symgeom.generated`` lives in a writable source checkout
    (:func:`symgeom.codegen.checkout_root`), else the user cache
    (:func:`symgeom.codegen.user_generated_dir`), never site-packages.
    """
    from . import checkout_root, generated_dir, user_generated_dir

    d = generated_dir()
    if checkout_root() is not None and os.access(d, os.W_OK | os.X_OK):
        return d
    return user_generated_dir()


def _refuse_installed(out: Path) -> None:
    from . import installed_location

    where = installed_location(out)
    if where is not None:
        raise WriteError(f"refusing to write generated modules into {Path(out).resolve()}: it is inside {where}, an "
                         "installed location (symgeom never writes into site-packages or its installed package); "
                         f"choose another --out, or omit it to write into {default_out_dir()}")


def generate(out_dir=None, *, check: bool = False, only=None, package_init: bool = True) -> Outcome:
    """Render every catalogue module; write the changed ones (or, with ``check``, only compare).

    Parameters
    ----------
    out_dir : path, optional
        Default :func:`default_out_dir` (``check``: the shipped modules, :func:`symgeom.codegen.generated_dir`).
    check : bool
        Write nothing; report in ``stale`` the files that are missing or would change.
    only : iterable of str, optional
        Catalogue module names (no ``__init__.py`` then).
    package_init : bool
        Also render ``__init__.py`` (the package ``symgeom.generated``).

    Returns
    -------
    Outcome
        The files written, unchanged and (``check``) stale, i.e. missing or that would change.

    Raises
    ------
    SpecError
        Unknown names in ``only``.
    WriteError
        ``out_dir`` is inside site-packages or the installed package (when writing), or cannot be
        written.
    """
    from . import generated_dir
    from .catalog import entries

    if out_dir is not None:
        out = Path(out_dir)
    else:
        out = generated_dir() if check else default_out_dir()
    chosen = [e for e in entries() if only is None or e.name in only]
    if only is not None:
        unknown = sorted(set(only) - {e.name for e in chosen})
        if unknown:
            from ..errors import SpecError
            raise SpecError(f"unknown catalogue module(s) {', '.join(unknown)}; "
                            f"known: {', '.join(e.name for e in entries())}")
    if not check:
        _refuse_installed(out)
    specs = [e.build() for e in chosen]
    files = [(f"{m.name}.py", m) for m in specs]
    if package_init and only is None:
        files.append(("__init__.py", None))
    written, unchanged, stale = [], [], []
    for rel, m in files:
        _resolve_target(out, rel)
        path = out / rel
        old = path.read_text(encoding="utf-8") if path.is_file() else None
        text = render_package_init(specs) if m is None else render_module(m)
        if old == text:
            unchanged.append(rel)
            continue
        stale.append(rel)
        if not check:
            write_atomic(out, rel, text)
            written.append(rel)
    return Outcome(str(out), tuple(written), tuple(unchanged), tuple(stale) if check else ())
