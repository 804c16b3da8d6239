"""Initial shapes written as expressions: a filament's deflection h(s) and a flat membrane's h(x, y) go
through the safe parser, are checked as lengths, meet the end conditions, and relax mode by mode at the
linear rates (beam modes of the end pair; Fourier modes at -(kappa q^3 + gamma q)/(4 eta))."""

import math

import pytest

from symgeom.errors import SceneError
from symgeom.scenes.plan import plan
from symgeom.scenes.run import run_scene
from symgeom.scenes.spec import parse

FILAMENT = '''
[scene]
object = "filament"
question = "dynamics"
[geometry]
L = "20 um"
a = "12.5 nm"
[parameters]
A = "4e-26 J*m"
eta = "1e-3 Pa*s"
[boundary]
base = "{base}"
tip = "{tip}"
[question]
shape = "{shape}"
{extra}
'''


def _filament(shape, base="hinged", tip="hinged", extra=""):
    return parse(FILAMENT.format(shape=shape, base=base, tip=tip, extra=extra), default_name="shape")


def test_hinged_shape_decays_mode_by_mode(tmp_path):
    p = plan(_filament("0.1*nm*(sin(pi*s/L) + 0.3*sin(2*pi*s/L))"))
    s = run_scene(p, progress=False, cache_dir=str(tmp_path)).summary
    assert s["initial_mode_amplitudes"][0] == pytest.approx(1e-10, rel=1e-9)
    assert s["initial_mode_amplitudes"][1] == pytest.approx(3e-11, rel=1e-9)
    assert s["residual"] < 1e-10
    zeta = p.scene.parameters["zeta_perp"]
    for k in (1, 2):   # (k pi/L)^4 A/zeta_perp, the hinged-hinged rates
        exact = (k * math.pi / 20e-6) ** 4 * 4e-26 / zeta
        assert s["linear_mode_decay_rates"][k - 1] == pytest.approx(exact, rel=1e-12)
    assert s["mode_decay_rates"][0] == pytest.approx(s["linear_mode_decay_rates"][0], rel=1e-4)
    assert s["mode_decay_rates"][1] == pytest.approx(s["linear_mode_decay_rates"][1], rel=5e-3)


def test_shape_must_be_a_length_meet_the_ends_and_be_data():
    with pytest.raises(SceneError, match="must be a length"):
        _filament("1e-10*sin(pi*s/L)")
    with pytest.raises(SceneError, match="inhomogeneous|dimension"):
        _filament("nm*sin(s)")
    with pytest.raises(SceneError, match="must vanish there"):
        plan(_filament("nm*cos(pi*s/L)"))
    with pytest.raises(SceneError, match="slope must vanish"):
        plan(_filament("nm*sin(pi*s/L)", base="clamped"))
    with pytest.raises(SceneError, match="not both"):
        plan(_filament("nm*sin(pi*s/L)", extra="mode = 2"))
    for hostile in ("__import__('os').system('true')", "nm*s.__class__", "(lambda: nm)()"):
        with pytest.raises(SceneError):
            _filament(hostile)


FLAT = '''
[scene]
object = "flat-membrane"
question = "dynamics"
[geometry]
L = "10 um"
[parameters]
kappa = "1e-19 J"
eta = "1e-3 Pa*s"
[question]
shape = "{shape}"
'''


def test_membrane_shape_relaxes_as_its_fourier_modes(tmp_path):
    p = plan(parse(FLAT.format(shape="nm*(cos(2*pi*x/L) + 0.5*sin(2*pi*(x + 2*y)/L))"), default_name="flat"))
    s = run_scene(p, progress=False, cache_dir=str(tmp_path)).summary
    assert s["modes"] == 4 and s["amplitude"] == pytest.approx(1.5e-9, rel=1e-6)
    assert s["excess_energy_ratio"] == pytest.approx(s["linear_excess_energy_ratio"], rel=1e-5)
    with pytest.raises(SceneError, match="resolve"):
        run_scene(plan(parse(FLAT.format(shape="nm*cos(2*pi*9*x/L)"), default_name="flat")), progress=False,
                  cache_dir=str(tmp_path))
