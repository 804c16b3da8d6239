"""symgeom flicker fit (issue 18): kappa and gamma recovered within their stated errors from movies of
symgeom's own simulator; every bad input is refused with an error naming the problem."""

from __future__ import annotations

import json

import numpy as np
import pytest

from symgeom.cli import main
from symgeom.problems.thermal.flicker import FlickerError, fit_flicker, validate_movie
from symgeom.problems.thermal.membrane import K_B, FluctuatingMembrane, MembraneThermalParams

KT = K_B * 298.0


def _movie(n=32, frames=64, gamma=0.0, spacing=1.0, seed=3, eta=None):
    p = MembraneThermalParams(kappa=20 * KT, eta=1e-3, T=298.0, L=10e-6, n=n, gamma=gamma)
    m = FluctuatingMembrane(p)
    dt = spacing / m.rate[m.rate > 0].min()
    mv = m.movie(frames, dt, seed=seed)
    data = {"h": mv.h, "dx": mv.dx, "dt": dt, "T": 298.0}
    if eta is not None:
        data["eta"] = eta
    return p, data


def test_recovers_kappa_within_its_error():
    for seed in (1, 2):
        p, data = _movie(seed=seed)
        fit = fit_flicker(data)
        assert abs(fit.kappa - p.kappa) < 3.5 * fit.kappa_error
        assert fit.kappa_error / p.kappa < 0.05
        assert abs(fit.gamma) < 3.5 * fit.gamma_error
        assert 0.3 < fit.chi2_dof < 2.5
        assert any("Nyquist" in r for r in fit.reasons)


def test_recovers_tension_and_checks_dynamics():
    q1 = 2 * np.pi / 10e-6
    gamma = 20 * KT * (4 * q1) ** 2                 # crossover at q = 4 q1
    p, data = _movie(gamma=gamma, frames=400, spacing=0.2, eta=1e-3)
    fit = fit_flicker(data)
    assert abs(fit.kappa - p.kappa) < 3.5 * fit.kappa_error
    assert abs(fit.gamma - gamma) < 3.5 * fit.gamma_error
    dyn = fit.dynamics
    assert dyn["checked"] and dyn["groups"] >= 2
    assert abs(dyn["rate_ratio_mean"] - 1) < 4 * dyn["rate_ratio_error"]


def test_cli_json_and_text(tmp_path, capsys):
    p, data = _movie()
    path = tmp_path / "movie.npz"
    np.savez(path, **data)
    assert main(["flicker", "fit", str(path), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert abs(out["kappa"] - p.kappa) < 3.5 * out["kappa_error"] and out["q_range_reasons"]
    assert main(["flicker", "fit", str(path), "--no-tension", "--qmax-fraction", "0.8"]) == 0
    text = capsys.readouterr().out
    assert "kappa = " in text and "k_BT" in text


@pytest.mark.parametrize("change, message", [
    (lambda d: d.pop("T"), "missing key 'T'"),
    (lambda d: d.update(extra=1.0), "unknown key"),
    (lambda d: d.update(h=d["h"][0]), "shape \\(frames, ny, nx\\)"),
    (lambda d: d["h"].__setitem__((3, 2, 1), np.nan), "non-finite value.*frame 3, row 2, column 1"),
    (lambda d: d.update(h=d["h"][:10]), "too short: 10 frames"),
    (lambda d: d.update(h=d["h"][:, :4, :4]), "too coarse"),
    (lambda d: d.update(dx=-1.0), "'dx' must be positive"),
    (lambda d: d.update(dt=np.array([1.0, 2.0])), "'dt' must be one real number"),
    (lambda d: d.update(h=d["h"] + 1e-7 * np.arange(d["h"].shape[2])[None, None, :]), "not periodic in x"),
    (lambda d: d.update(h=d["h"][:, :20, :]), "not periodic in y"),
    (lambda d: d.update(h=np.zeros_like(d["h"])), "flat in every frame"),
])
def test_bad_movies_are_refused(change, message):
    _, data = _movie(n=32, frames=32)
    data = {k: (v.copy() if isinstance(v, np.ndarray) else v) for k, v in data.items()}
    change(data)
    with pytest.raises(FlickerError, match=message):
        fit_flicker(data)


def test_cli_bad_files(tmp_path, capsys):
    assert main(["flicker", "fit", str(tmp_path / "none.npz")]) == 1
    assert "no such file" in capsys.readouterr().err
    bad = tmp_path / "bad.npz"
    bad.write_text("not a zip")
    assert main(["flicker", "fit", str(bad)]) == 1
    assert "not a readable .npz" in capsys.readouterr().err
    obj = tmp_path / "obj.npz"
    np.savez(obj, h=np.array([{"a": 1}], dtype=object), dx=1.0, dt=1.0, T=300.0)
    assert main(["flicker", "fit", str(obj)]) == 1
    assert "symgeom flicker fit: movie:" in capsys.readouterr().err


def test_too_short_for_the_correlation_time():
    """Frames far closer than the modes' correlation times: the slow modes are left out, then no answer."""
    _, data = _movie(frames=24, spacing=1e-6)
    with pytest.raises(FlickerError, match="too short|not determined"):
        fit_flicker(data)


def test_options_checked():
    _, data = _movie(frames=32)
    with pytest.raises(FlickerError, match="qmax_fraction"):
        fit_flicker(data, qmax_fraction=1.5)
    assert validate_movie(data)["eta"] is None
