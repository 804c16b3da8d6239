"""The generated-module cache of scene runs: derive only what the plan keeps, render once.

A scene run needs a few generated NumPy kernels (the filament RFT right-hand sides, the Monge
membrane forces, the tube's dynamical factor).  A :class:`Recipe` names the module and the physics
the plan keeps (e.g. ``filament_rft`` with or without twist); :meth:`Recipe.build` derives its
:class:`~symgeom.codegen.spec.ModuleSpec`:

* ``filament_rft(twist=True)``: the catalogue's spec (:func:`symgeom.codegen.catalog.filament_rft`,
  the Kirchhoff energy A/2 (Omega_1^2 + Omega_2^2) + C/2 Omega_3^2, eq. st_rodE);
* ``filament_rft(twist=False)``: the same derivation
  (:func:`symgeom.mechanics.rod_motion.rft_equations`) for the bend-only energy
  A/2 (Omega_1^2 + Omega_2^2): no C Omega_3 r' x r'' term in the force (eq. F), so the kernel has
  neither the twist modulus nor Omega_3 among its inputs;
* ``membrane_monge(tension=True)``: the catalogue's Monge spec (eqs. fmembrane, fsoap);
  ``tension=False``: one function ``membrane_forces`` without the film force 2 gamma H;
* ``tube``: the catalogue's tube spec (eq. polygrowth).

:class:`KernelCache` renders a spec into the cache directory (default ``$SYMGEOM_CACHE`` or
``~/.cache/symgeom/generated``; never the repository's ``generated/``) under the file name
``<module>_<signature>.py`` (the spec signature, :meth:`ModuleSpec.signature`), written atomically,
(if the default is not writable, ``<tmp>/symgeom-<uid>/generated``),
and imports it by path.  A second request for the same spec renders nothing (status ``hit``).  To
avoid even the derivation, each recipe records the signature it produced in
``recipes/<fingerprint>.json``, the fingerprint hashing the recipe, the symgeom and SymPy versions
and the source of the derivation and code-generation layers; a changed derivation changes the
fingerprint (derived again) and, if the spec changed, the signature (a new file).

Examples
--------
>>> import tempfile
>>> tmp = tempfile.TemporaryDirectory()
>>> cache = KernelCache(tmp.name)
>>> k = cache.get(filament_recipe(twist=False))
>>> k.status, k.derived, 'C' in k.inputs('velocity')
('miss', True, False)
>>> cache2 = KernelCache(cache.directory)
>>> k2 = cache2.get(filament_recipe(twist=False))
>>> k2.status, k2.derived, k2.signature == k.signature
('hit', False, True)
>>> tmp.cleanup()
"""

from __future__ import annotations

import hashlib
import importlib.util
import inspect
import json
import os
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from .._version import __version__
from .scene import SceneError

__all__ = ["Recipe", "filament_recipe", "monge_recipe", "tube_recipe", "CachedModule", "KernelCache",
           "KernelAdapter", "default_cache_dir", "RECIPE_MODULES"]

#: the modules a recipe can build, with the options each takes
RECIPE_MODULES = {"filament_rft": ("twist",), "membrane_monge": ("tension",), "tube": ()}


def default_cache_dir() -> Path:
    """``$SYMGEOM_CACHE`` if set, else ``~/.cache/symgeom/generated``."""
    env = os.environ.get("SYMGEOM_CACHE")
    return Path(env).expanduser() if env else Path.home() / ".cache" / "symgeom" / "generated"


def _writable(d: Path) -> bool:
    p = d
    while not p.exists():
        p = p.parent
    return os.access(p, os.W_OK | os.X_OK)


def _usable_default() -> Path:
    """:func:`default_cache_dir`, or ``<tmp>/symgeom-<uid>/generated`` when that is not writable
    (and ``$SYMGEOM_CACHE`` is not set: an explicit choice is never replaced)."""
    d = default_cache_dir()
    if os.environ.get("SYMGEOM_CACHE") or _writable(d):
        return d
    return _fallback_dir()


def _fallback_dir() -> Path:
    """``<tmp>/symgeom-<uid>/generated``: the cache when the default cannot be written."""
    import tempfile
    uid = os.getuid() if hasattr(os, "getuid") else "user"
    return Path(tempfile.gettempdir()) / f"symgeom-{uid}" / "generated"


# ------------------------------------------------------------------------------ spec builders
@lru_cache(maxsize=None)
def _bend_only_filament_spec():
    """ModuleSpec ``filament_rft_bend``: the RFT equations of the bend-only rod (no twist)."""
    import sympy as sp

    from ..codegen.catalog import filament_rft
    from ..mechanics.rod import OMEGA, RodEnergy

    A = sp.Symbol("A", positive=True)
    energy = RodEnergy(A / 2 * (OMEGA[0] ** 2 + OMEGA[1] ** 2), (A,), "bend-only")
    return filament_rft(energy, "filament_rft_bend", "Resistive-force-theory equations of a bend-only filament "
                        "(twist dropped by the scene plan).")


@lru_cache(maxsize=None)
def _monge_no_tension_spec():
    """ModuleSpec ``membrane_monge_bend``: n . f_bend, H, K, sqrt(g) on the Monge patch (no film tension)."""
    from ..codegen.catalog import MEMBRANE_SIGN_NOTE, membrane_expressions
    from ..codegen.spec import FunctionSpec, Input, ModuleSpec, Output, jet_inputs
    from ..geometry import charts

    ex = membrane_expressions(charts.monge())
    outs = (Output("bending_force_normal", ex["bending"], "energy/length^3", "n . f_bend"),
            Output("mean_curvature", ex["H"], "length^-1", "H = K^a_a/2"),
            Output("gaussian_curvature", ex["K"], "length^-2", "K = det K^a_b"),
            Output("sqrt_g", ex["sqrt_g"], "1", "sqrt(g)"))
    ins = list(jet_inputs([o.expr for o in outs], units=None, description="{name}"))
    ins.append(Input("kappa", ex["kappa"], "parameter", "energy", "bending rigidity kappa"))
    f = FunctionSpec("membrane_forces", tuple(ins), outs, summary="n . f_bend, H, K and sqrt(g) on a Monge patch "
                     "z = h(x, y) (no film tension), exact and nonlinear.", equation="fmembrane",
                     notes=MEMBRANE_SIGN_NOTE, tuple_name="MembraneForces")
    return ModuleSpec("membrane_monge_bend", "Membrane bending force and curvatures on a Monge patch (tension "
                      "dropped by the scene plan).", (f,), section="Sec. IV A-B, eq. (fmembrane)",
                      description="Exact nonlinear expressions derived from symgeom.geometry. " + MEMBRANE_SIGN_NOTE)


@dataclass(frozen=True)
class Recipe:
    """A generated module a plan needs: ``module`` (a key of :data:`RECIPE_MODULES`) and the physics
    ``options`` kept (sorted ``(name, value)`` pairs)."""

    module: str
    options: tuple = ()

    def __post_init__(self):
        if self.module not in RECIPE_MODULES:
            raise SceneError(f"cache: unknown module recipe {self.module!r}; known: {', '.join(RECIPE_MODULES)}")
        opts = tuple(sorted((str(k), v) for k, v in dict(self.options).items()))
        bad = [k for k, _ in opts if k not in RECIPE_MODULES[self.module]]
        if bad:
            raise SceneError(f"cache: recipe {self.module!r} has no option(s) {bad}")
        object.__setattr__(self, "options", opts)

    @property
    def key(self) -> str:
        """Human-readable key, e.g. ``filament_rft[twist=False]``."""
        return self.module + ("[" + ",".join(f"{k}={v}" for k, v in self.options) + "]" if self.options else "")

    def option(self, name, default=None):
        return dict(self.options).get(name, default)

    def build(self):
        """Derive the ModuleSpec (the expensive symbolic step)."""
        from ..codegen import catalog
        if self.module == "filament_rft":
            return catalog.filament_rft() if self.option("twist", True) else _bend_only_filament_spec()
        if self.module == "membrane_monge":
            return catalog.membrane_monge() if self.option("tension", True) else _monge_no_tension_spec()
        return catalog.tube()


def filament_recipe(twist: bool = True) -> Recipe:
    """The RFT filament kernel, with (Kirchhoff) or without the twist terms."""
    return Recipe("filament_rft", (("twist", bool(twist)),))


def monge_recipe(tension: bool = True) -> Recipe:
    """The Monge membrane kernel, with or without the film tension force."""
    return Recipe("membrane_monge", (("tension", bool(tension)),))


def tube_recipe() -> Recipe:
    """The tube's dynamical factor and growth rate."""
    return Recipe("tube")


_SOURCE_PARTS = ("codegen", "mechanics", "geometry", "stability", "linearize", "solvers",
                 "jets.py", "algebra.py", "tensor.py", "_version.py", "errors.py", "scenes/cache.py")


@lru_cache(maxsize=1)
def source_digest() -> str:
    """SHA-256 over the source of the derivation and code-generation layers (and this module)."""
    root = Path(__file__).resolve().parent.parent
    h = hashlib.sha256()
    for part in _SOURCE_PARTS:
        p = root / part
        files = [p] if p.is_file() else sorted(q for q in p.rglob("*") if q.suffix in (".py", ".j2") and q.is_file())
        for q in files:
            h.update(str(q.relative_to(root)).encode())
            h.update(q.read_bytes())
    return h.hexdigest()


def _fingerprint(recipe: Recipe) -> str:
    import sympy
    text = f"{recipe.key}\nsymgeom {__version__}\nsympy {sympy.__version__}\nsource {source_digest()}"
    return hashlib.sha256(text.encode()).hexdigest()


class KernelAdapter:
    """A generated module whose functions accept (and ignore) keyword arguments they do not declare.

    A reduced kernel (e.g. without twist) declares fewer inputs than the full one; the solvers pass
    the full set, so each function is wrapped to pick the arguments it takes.  Functions missing
    from the module are supplied by ``extras`` (name -> callable), e.g. a zero film force.
    """

    def __init__(self, module, extras=None):
        self._module = module
        self._extras = dict(extras or {})
        self._wrapped = {}

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        if name in self._wrapped:
            return self._wrapped[name]
        if name in self._extras:
            fn = self._extras[name]
        else:
            target = getattr(self._module, name)
            if not callable(target):
                return target
            params = inspect.signature(target).parameters
            keep = frozenset(params)

            def fn(*args, _t=target, _keep=keep, **kw):
                return _t(*args, **{k: v for k, v in kw.items() if k in _keep})
            fn.__name__ = name
            fn.__doc__ = target.__doc__
        self._wrapped[name] = fn
        return fn


@dataclass(frozen=True)
class CachedModule:
    """A loaded cached module: its recipe, spec name and signature, path, ``status`` (``hit``: the
    file existed and nothing was rendered; ``miss``: rendered now), whether the spec was ``derived``
    in this call, and the imported ``module``."""

    recipe: Recipe
    name: str
    signature: str
    path: str
    status: str
    derived: bool
    module: object = field(default=None, compare=False, repr=False)

    def inputs(self, function: str) -> tuple:
        """Names of the keyword arguments of one generated function."""
        return tuple(p for p in inspect.signature(getattr(self.module, function)).parameters if p != "check_finite")

    def adapter(self, extras=None) -> KernelAdapter:
        return KernelAdapter(self.module, extras)

    def to_dict(self) -> dict:
        return {"recipe": self.recipe.key, "module": self.name, "signature": self.signature,
                "file": os.path.basename(self.path), "status": self.status, "derived": self.derived}


def _header_signature(path: Path):
    try:
        with open(path, encoding="utf-8") as fh:
            for _ in range(6):
                line = fh.readline()
                if line.startswith("# spec signature:"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        return None
    return None


class KernelCache:
    """Generated modules rendered into ``directory`` by spec signature (see the module docstring).

    Parameters
    ----------
    directory : path, optional
        Default :func:`default_cache_dir`.  The repository's ``generated/`` is refused.
    """

    def __init__(self, directory=None):
        d = Path(directory).expanduser() if directory is not None else _usable_default()
        from ..codegen import generated_dir
        if d.resolve() == generated_dir().resolve():
            raise SceneError(f"cache directory {d} is the repository's generated/ directory; choose another "
                             "(--cache-dir or $SYMGEOM_CACHE)")
        self.directory = d.resolve()
        # an explicit choice (argument or $SYMGEOM_CACHE) is never replaced; the default falls back
        # to the temporary directory when writing into it fails (permissions checks can pass and the
        # write still fail, e.g. a read-only or policy-restricted home)
        self._may_fall_back = directory is None and not os.environ.get("SYMGEOM_CACHE")
        self._loaded = {}
        self.log = []

    def path_for(self, name: str, signature: str) -> Path:
        return self.directory / f"{name}_{signature}.py"

    def _record_path(self, recipe: Recipe) -> Path:
        return self.directory / "recipes" / f"{_fingerprint(recipe)}.json"

    def _lookup(self, recipe: Recipe):
        rec = self._record_path(recipe)
        try:
            data = json.loads(rec.read_text(encoding="utf-8"))
            name, sig = data["module"], data["signature"]
        except (OSError, ValueError, KeyError, TypeError):
            return None
        path = self.path_for(name, sig)
        return (name, sig) if _header_signature(path) == sig else None

    def get(self, recipe: Recipe) -> CachedModule:
        """Load the module of ``recipe``: from the file if its signature is known and present (no
        derivation, no rendering), else derive the spec and render it if its file is missing."""
        if recipe in self._loaded:
            return self._loaded[recipe]
        from ..codegen.render import WriteError, render_module, write_atomic
        found = self._lookup(recipe)
        derived = found is None
        if found is None:
            spec = recipe.build()
            name, sig = spec.name, spec.signature()
        else:
            spec = None
            name, sig = found
        path = self.path_for(name, sig)
        status = "hit"
        try:
            try:        # create the directory tree here (the atomic writer creates one level only)
                (self.directory / "recipes").mkdir(parents=True, exist_ok=True)
            except OSError as e:
                raise WriteError(f"cannot create the cache directory {self.directory}: {e.strerror or e}") from e
            if _header_signature(path) != sig:
                spec = recipe.build() if spec is None else spec
                write_atomic(self.directory, path.name, render_module(spec))
                status = "miss"
            if derived:
                write_atomic(self.directory, f"recipes/{self._record_path(recipe).name}",
                             json.dumps({"recipe": recipe.key, "module": name, "signature": sig,
                                         "symgeom": __version__}, indent=1, sort_keys=True) + "\n")
        except WriteError as e:
            fb = _fallback_dir().resolve()
            if self._may_fall_back and self.directory != fb:
                self.directory = fb
                return self.get(recipe)
            raise SceneError(f"cannot write the generated-module cache: {e}") from e
        module = self._import(path, name, sig)
        out = CachedModule(recipe, name, sig, str(path), status, derived, module)
        self._loaded[recipe] = out
        self.log.append(out)
        return out

    @staticmethod
    def _import(path: Path, name: str, sig: str):
        modname = f"_symgeom_scene_cache.{name}_{sig[:16]}"
        spec = importlib.util.spec_from_file_location(modname, path)
        if spec is None or spec.loader is None:
            raise SceneError(f"cannot import the cached module {path}")
        mod = importlib.util.module_from_spec(spec)
        try:
            spec.loader.exec_module(mod)
        except Exception as e:       # a corrupt cache file: say which, so the user can delete it
            raise SceneError(f"cached module {path} does not import ({type(e).__name__}: {e}); delete it") from e
        if getattr(mod, "SIGNATURE", sig) != sig:
            raise SceneError(f"cached module {path} has signature {mod.SIGNATURE}, expected {sig}")
        return mod

    def info(self) -> list:
        """JSON-able records of every module this cache served."""
        return [m.to_dict() for m in self.log]
