"""The review's figures, regenerated from symgeom's own results (``symgeom docs figures``).

* ``circlehelix`` (Fig. circlehelix, Sec. III A): the rods of Omega_circle and Omega_helix with the
  path of the tip of d_1 (black), reconstructed by :func:`symgeom.geometry.frames.circlehelix_paths`
  from d_a' = Omega x d_a (eq. Omstrain).  Three panels: Omega_circle as printed (a helix of radius
  R/5 and pitch 4 pi R/5, erratum eq-022 of docs/audit.md), Omega_circle with the sign of the d_2
  term flipped (the closed circle of radius R) and Omega_helix (radius R/2, pitch pi R).
* ``twirling_eigenfunction`` (Sec. III F): the critical mode f(s) of xi = x + i y at the onset of
  whirling, :func:`symgeom.stability.twirling.eigenfunction` (clamped base, free tip, f(L) = 1),
  and the whirling centreline it describes.
* ``pearling`` and ``buckling`` (Figs. fig:pearling and fig:buckling, Sec. IV E): the growth rate
  lambda mu a^2/kappa of eq. polygrowth against q a, :func:`symgeom.stability.tube.growth_rate`,
  solid for l_SD/a = 1000 at several pbar = p a^3/kappa, dashed for l_SD/a = infinity (the
  parameter sets of :mod:`symgeom.reproduce.figures`).

The data functions (``*_data``) need only NumPy; drawing needs matplotlib (the ``plot`` extra),
imported only inside :func:`write_figures`, which raises :class:`~symgeom.doctools.DocsError` when
it is missing.  Output is deterministic: matplotlib's default style (``rcdefaults``), the Agg
canvas without pyplot, a fixed size and dpi and no metadata (``metadata={'Software': None}``);
a file is rewritten only when its bytes change.

Examples
--------
>>> d = growth_data("pearling")
>>> [c["label"] for c in d["curves"]][-1]
'pbar = 3, l_SD/a = inf'
>>> bool(abs(circlehelix_data()["corrected"]["r"][-1]).max() < 1e-10)   # the circle closes
True
"""

from __future__ import annotations

import io
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import DocsError

__all__ = ["FIGURES", "FigureOptions", "circlehelix_data", "twirling_data", "growth_data", "draw",
           "write_figures"]

FIGURES = ("circlehelix", "twirling_eigenfunction", "pearling", "buckling")


@dataclass(frozen=True)
class FigureOptions:
    """Settings of :func:`write_figures`.

    Parameters
    ----------
    dpi : int
        Resolution of the PNG files.
    twirling_n : int
        Ultraspherical coefficients of the twirling eigenproblem (the onset is converged to
        ~1e-14 from n = 32 on).
    radius : float
        R of Fig. circlehelix.
    """

    dpi: int = 110
    twirling_n: int = 48
    radius: float = 1.0


# --------------------------------------------------------------------------- data (NumPy only)
def circlehelix_data(radius: float = 1.0) -> dict:
    """Centrelines ``r`` and d_1-tip paths ``tip`` of the three rods of Fig. circlehelix:
    ``'printed'`` (Omega_circle as printed), ``'corrected'`` (Omega_2 -> -Omega_2, the circle)
    and ``'helix'`` (Omega_helix), each over 2 pi R of arclength."""
    from ..geometry.frames import circlehelix_paths
    printed = circlehelix_paths(radius)
    corrected = circlehelix_paths(radius, corrected=True)
    return {"printed": printed["circle"], "corrected": corrected["circle"], "helix": printed["helix"]}


def twirling_data(n: int = 48, points: int = 201) -> dict:
    """Onset of whirling (clamped base, free tip) and its eigenfunction on ``points`` values of
    u = s/L: ``{'onset', 'u', 'f'}`` with f complex, f(1) = 1."""
    from ..stability.twirling import eigenfunction, onset
    o = onset(n=n)
    u, f = eigenfunction(o, np.linspace(0.0, 1.0, points))
    return {"onset": o, "u": u, "f": f}


def growth_data(kind: str) -> dict:
    """Growth-rate curves of Fig. fig:pearling (``kind='pearling'``) or fig:buckling:
    ``{'curves': [{'label', 'pbar', 'lsd', 'qa', 'rate', 'dashed'}], 'ylim'}``."""
    from ..reproduce import figures as rf
    if kind not in ("pearling", "buckling"):
        raise DocsError(f"growth_data: kind must be 'pearling' or 'buckling', not {kind!r}")
    curves = []
    for label, qa, rate, dashed in rf.curves(kind):
        pbar = float(label.split("pbar = ")[1].split(",")[0])
        curves.append({"label": label, "pbar": pbar, "lsd": np.inf if dashed else 1000.0,
                       "qa": np.asarray(qa), "rate": np.asarray(rate), "dashed": bool(dashed)})
    top = 1.15 * max(float(np.max(c["rate"])) for c in curves)
    ylim = (-0.6 * top, top)
    return {"curves": curves, "ylim": ylim}


# --------------------------------------------------------------------------- drawing
def _matplotlib():
    try:
        import matplotlib
        from matplotlib.figure import Figure
        import mpl_toolkits.mplot3d  # noqa: F401  (registers the 3d projection)
    except ImportError as e:
        raise DocsError("symgeom docs figures needs matplotlib: pip install -e \".[plot]\"") from e
    return matplotlib, Figure


def _equal_3d(ax, *arrays):
    pts = np.concatenate(arrays)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    mid, half = (lo + hi) / 2, max((hi - lo).max() / 2, 1e-9)
    for setter, m in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), mid):
        setter(m - half, m + half)
    ax.set_box_aspect((1, 1, 1))


def _draw_circlehelix(Figure, opts):
    d = circlehelix_data(opts.radius)
    fig = Figure(figsize=(10.5, 3.9))
    titles = {"printed": "$\\Omega_{circle}$ as printed:\nhelix, radius R/5, pitch 4$\\pi$R/5",
              "corrected": "$\\Omega_{circle}$ with $\\Omega_2\\to-\\Omega_2$:\nclosed circle, radius R",
              "helix": "$\\Omega_{helix}$:\nhelix, radius R/2, pitch $\\pi$R"}
    for k, name in enumerate(("printed", "corrected", "helix")):
        ax = fig.add_subplot(1, 3, k + 1, projection="3d")
        r, tip = d[name]["r"], d[name]["tip"]
        ax.plot(*r.T, color="tab:blue", lw=3.0, alpha=0.55, label="centreline")
        ax.plot(*tip.T, color="black", lw=0.9, label="tip of $d_1$")
        _equal_3d(ax, r, tip)
        ax.set_title(titles[name], fontsize=9)
        ax.tick_params(labelsize=6)
        ax.view_init(elev=22, azim=-60)
        if k == 0:
            ax.legend(fontsize=7, loc="upper left")
    fig.suptitle("Fig. circlehelix: curvature 1/R and twist 1/R (R = %g)" % opts.radius, fontsize=10)
    fig.subplots_adjust(left=0.0, right=1.0, bottom=0.02, top=0.82, wspace=0.05)
    return fig


def _draw_twirling(Figure, opts):
    d = twirling_data(opts.twirling_n)
    o, u, f = d["onset"], d["u"], d["f"]
    fig = Figure(figsize=(9.0, 3.6))
    ax = fig.add_subplot(1, 2, 1)
    ax.plot(u, f.real, label="Re f")
    ax.plot(u, f.imag, label="Im f")
    ax.plot(u, np.abs(f), "k--", lw=1, label="|f|")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("s / L")
    ax.set_ylabel("f(s), f(L) = 1")
    ax.set_title("critical mode at $\\omega_c\\zeta_r L^2/A$ = %.4f" % o.omega_c, fontsize=9)
    ax.legend(fontsize=8)
    ax3 = fig.add_subplot(1, 2, 2, projection="3d")
    eps = 0.25
    for k, phase in enumerate(np.linspace(0, 2 * np.pi, 6, endpoint=False)):
        xi = eps * f * np.exp(1j * phase)
        ax3.plot(xi.real, xi.imag, u, lw=1.2, color=str(0.15 + 0.13 * k))
    ax3.plot([0, 0], [0, 0], [0, 1], "k:", lw=0.8)
    ax3.set_xlim(-eps, eps)
    ax3.set_ylim(-eps, eps)
    ax3.set_zlim(0, 1)
    ax3.set_box_aspect((0.6, 0.6, 1.2))
    ax3.set_xlabel("x/L", fontsize=7)
    ax3.set_ylabel("y/L", fontsize=7)
    ax3.set_zlabel("s/L", fontsize=7)
    ax3.tick_params(labelsize=6)
    ax3.set_title("whirling shape x + i y = %.2g f(s) e$^{i\\chi t}$,\n"
                  "$\\chi\\zeta_\\perp L^4/A$ = %.3f (six phases)" % (eps, abs(o.chi)), fontsize=9)
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.14, top=0.86, wspace=0.15)
    return fig


def _draw_growth(Figure, kind, opts):
    d = growth_data(kind)
    fig = Figure(figsize=(5.6, 3.8))
    ax = fig.add_subplot(1, 1, 1)
    for c in d["curves"]:
        ax.plot(c["qa"], c["rate"], "--" if c["dashed"] else "-", label=c["label"])
    ax.axhline(0, color="k", lw=0.5)
    if kind == "buckling":
        qs = float(np.sqrt(1 + np.sqrt(2)))
        ax.axvline(qs, color="0.5", lw=0.8, ls=":")
        ax.annotate("$q^*a=\\sqrt{1+\\sqrt{2}}$", (qs, d["ylim"][0] * 0.9), fontsize=8,
                    xytext=(4, 0), textcoords="offset points")
    ax.set_ylim(*d["ylim"])
    ax.set_xlim(0, float(d["curves"][0]["qa"].max()))
    ax.set_xlabel("$qa$")
    ax.set_ylabel("$\\lambda\\mu a^2/\\kappa$")
    ax.set_title("Fig. fig:%s: %s of a tubular polymersome (eq. polygrowth)" % (kind, kind), fontsize=9)
    ax.legend(fontsize=7)
    fig.subplots_adjust(left=0.14, right=0.97, bottom=0.13, top=0.91)
    return fig


def draw(name: str, options: FigureOptions = FigureOptions()):
    """A matplotlib ``Figure`` (not attached to pyplot) of one of :data:`FIGURES`."""
    _, Figure = _matplotlib()
    if name == "circlehelix":
        return _draw_circlehelix(Figure, options)
    if name == "twirling_eigenfunction":
        return _draw_twirling(Figure, options)
    if name in ("pearling", "buckling"):
        return _draw_growth(Figure, name, options)
    raise DocsError(f"symgeom docs figures: unknown figure {name!r}; known: {', '.join(FIGURES)}")


def _png_bytes(fig, dpi: int) -> bytes:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    FigureCanvasAgg(fig)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, metadata={"Software": None})
    return buf.getvalue()


def _atomic_write_bytes(path: Path, data: bytes) -> None:
    from ..atomic import write_bytes

    write_bytes(path, data, parents=False)


def write_figures(out_dir="docs/figures", names=None, options: FigureOptions = FigureOptions()) -> list[Path]:
    """Draw the figures ``names`` (default all of :data:`FIGURES`) into ``out_dir`` as
    ``NAME.png``; returns the paths (each rewritten only if its bytes changed)."""
    matplotlib, _ = _matplotlib()
    names = list(FIGURES if names is None else names)
    for n in names:
        if n not in FIGURES:
            raise DocsError(f"symgeom docs figures: unknown figure {n!r}; known: {', '.join(FIGURES)}")
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise DocsError(f"symgeom docs figures: cannot create {out}: {e}") from e
    paths = []
    with matplotlib.rc_context():
        matplotlib.rcdefaults()
        matplotlib.rcParams["svg.hashsalt"] = "symgeom"
        for n in names:
            data = _png_bytes(draw(n, options), options.dpi)
            p = out / f"{n}.png"
            if not p.exists() or p.read_bytes() != data:
                _atomic_write_bytes(p, data)
            paths.append(p)
    return paths
