"""Figures of Sec. IV E: dimensionless growth rate lambda mu a^2/kappa against q a for pearling
(several pbar, l_SD/a = 1000, and pbar = 3 with l_SD/a = infinity) and buckling.

matplotlib is optional (the ``plot`` extra) and imported only here.
"""

from __future__ import annotations

import os

import numpy as np

__all__ = ["write_figures", "curves"]

PEARLING = (1.5, 2.0, 3.0, 5.0)
BUCKLING = (-5.0, -5.5, -6.0)


def curves(kind: str):
    """[(label, qa, rate, dashed)] for 'pearling' or 'buckling'."""
    from ..stability.tube import growth_rate
    qa = np.linspace(1e-3, 1.6 if kind == "pearling" else 2.6, 600)
    out = []
    for pb in (PEARLING if kind == "pearling" else BUCKLING):
        out.append((f"pbar = {pb:g}, l_SD/a = 1000", qa, growth_rate(qa, pb, 1000.0), False))
    pb = 3.0 if kind == "pearling" else BUCKLING[-1]
    out.append((f"pbar = {pb:g}, l_SD/a = inf", qa, growth_rate(qa, pb, np.inf), True))
    return out


def write_figures(directory: str) -> str:
    """Write pearling.png and buckling.png into ``directory``; returns a message."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return ("symgeom reproduce: --figures needs matplotlib (pip install 'symgeom[plot]'); "
                "no figures written")
    os.makedirs(directory, exist_ok=True)
    paths = []
    for kind in ("pearling", "buckling"):
        fig, ax = plt.subplots(figsize=(5, 3.5))
        for label, x, y, dashed in curves(kind):
            ax.plot(x, y, "--" if dashed else "-", label=label)
        ax.axhline(0, color="k", lw=0.5)
        ax.set_xlabel("q a")
        ax.set_ylabel("lambda mu a^2 / kappa")
        ax.set_title(f"{kind} of a tubular polymersome")
        if kind == "buckling":
            ax.set_ylim(-1, 0.6)
        else:
            ax.set_ylim(-1, 2.5)
        ax.legend(fontsize=7)
        fig.tight_layout()
        p = os.path.join(directory, f"{kind}.png")
        fig.savefig(p, dpi=120)
        plt.close(fig)
        paths.append(p)
    return "figures written: " + ", ".join(paths)
