"""``symgeom scene``: list / plan / run / sweep, exit codes and error messages (issue 10)."""

import json

import pytest

from symgeom.cli import main
from symgeom.scenes.scene import builtin_names

TETHER_SWEEP = """
[scene]
name = "tethers"
object = "tube"
question = "equilibrium"
[energy]
terms = ["bend", "tension"]
[parameters]
kappa = "1e-20 J"
gamma = "1e-5 N/m"
[sweep]
gamma = ["1e-5 N/m", "4e-5 N/m"]
"""


def _run(capsys, *argv):
    rc = main(["scene", *argv])
    out, err = capsys.readouterr()
    return rc, out, err


def test_list(capsys):
    rc, out, err = _run(capsys, "list")
    assert rc == 0 and err == ""
    lines = out.strip().splitlines()
    assert [ln.split()[0] for ln in lines] == list(builtin_names())
    assert all(len(ln.split()) > 3 for ln in lines)      # name, object, question and a description


def test_plan_text_and_json(capsys):
    rc, out, _ = _run(capsys, "plan", "filament-relaxation")
    assert rc == 0 and "model: filament.relaxation" in out and "inextensible constraint" in out
    rc, out, _ = _run(capsys, "plan", "tube-pearling", "--json")
    d = json.loads(out)
    assert rc == 0 and d["model"] == "tube.pearling"
    assert {t["name"]: t["status"] for t in d["terms"]}["membrane-viscosity"] == "kept"


def test_plan_set_and_keep_all(capsys):
    rc, out, _ = _run(capsys, "plan", "tube-pearling", "--json", "--set", "pbar=-6")
    assert rc == 0 and json.loads(out)["model"] == "tube.buckling"
    rc, out, _ = _run(capsys, "plan", "filament-relaxation", "--json", "--keep-all")
    assert rc == 0 and json.loads(out)["options"]["twist"] is True


def test_plan_file(capsys, tmp_path):
    f = tmp_path / "t.toml"
    f.write_text(TETHER_SWEEP)
    rc, out, _ = _run(capsys, "plan", str(f))
    assert rc == 0 and "scene tethers" in out and "tube.tether" in out


@pytest.mark.parametrize("argv, needle", [
    (("plan", "no-such-scene"), "no-such-scene"),
    (("plan", "tether", "--set", "gama=1 N/m"), "did you mean 'gamma'"),
    (("plan", "tether", "--set", "gamma=1"), "missing unit"),
    (("plan", "tether", "--set", "gamma=-1 N/m"), "positive tension"),
    (("plan", "twirling", "--set", "omega0=__import__('os').getcwd()"), ".getcwd"),
    (("run", "/nonexistent/dir/x.toml"), "does not exist"),
])
def test_errors_exit_2_without_traceback(capsys, argv, needle):
    rc, out, err = _run(capsys, *argv)
    assert rc == 2 and needle in err and "Traceback" not in err and out == ""


def test_bad_file_exit_2(capsys, tmp_path):
    f = tmp_path / "bad.toml"
    f.write_text(TETHER_SWEEP.replace('kappa = "1e-20 J"', 'kappa = "1e-20 m"'))
    rc, _, err = _run(capsys, "plan", str(f))
    assert rc == 2 and "parameters.kappa" in err and "inconsistent dimension" in err


def test_no_action_exit_2(capsys):
    rc, _, err = _run(capsys)
    assert rc == 2 and "choose an action" in err


def test_run_writes_results(capsys, tmp_path):
    out_dir = tmp_path / "out"
    rc, out, err = _run(capsys, "run", "tether", "--out", str(out_dir), "--no-progress",
                        "--cache-dir", str(tmp_path / "cache"))
    assert rc == 0, err
    assert "model tube.tether" in out and "radius" in out
    rec = json.loads((out_dir / "result.json").read_text())
    assert rec["plan"]["model"] == "tube.tether" and rec["scene"]["name"] == "tether"
    assert (out_dir / "scene.toml").read_text().startswith("# A membrane tether")


def test_sweep_local(capsys, tmp_path):
    f = tmp_path / "tethers.toml"
    f.write_text(TETHER_SWEEP)
    out_dir = tmp_path / "sweep"
    argv = ("sweep", str(f), "--out", str(out_dir), "--processes", "1", "--no-progress",
            "--cache-dir", str(tmp_path / "cache"))
    rc, out, err = _run(capsys, *argv)
    assert rc == 0, err
    assert "2 points, 2 computed, 0 reused" in out
    rc, out, err = _run(capsys, *argv)                    # resume: nothing recomputed
    assert rc == 0 and "2 points, 0 computed, 2 reused" in out


def test_sweep_needs_a_sweep_table(capsys, tmp_path):
    rc, _, err = _run(capsys, "sweep", "tether", "--out", str(tmp_path / "s"), "--processes", "1")
    assert rc == 2 and "sweep" in err


def test_set_question_options(capsys):
    rc, out, err = _run(capsys, "plan", "tube-pearling", "--json", "--set", "q_range=[0.01, 2.0]", "--set", "points=50")
    assert rc == 0, err
    rc, _, err = _run(capsys, "plan", "tube-pearling", "--set", "q_range=[2.0, 0.01]")
    assert rc == 2 and "question.q_range" in err
    rc, _, err = _run(capsys, "plan", "filament-relaxation", "--set", "twist=maybe")
    assert rc == 2 and "question.twist" in err and "true or false" in err
    with pytest.raises(SystemExit) as e:                 # argparse: usage error, exit 2
        main(["scene", "plan", "tether", "--set", "gamma"])
    assert e.value.code == 2 and "key=value" in capsys.readouterr().err


def test_interrupted_sweep_exits_130_and_says_how_to_resume(capsys, tmp_path, monkeypatch):
    import symgeom.scenes.sweep as S

    def interrupted(*a, **k):
        (tmp_path / "s" / "points").mkdir(parents=True)
        (tmp_path / "s" / "points" / "p1.json").write_text("{}")
        raise KeyboardInterrupt
    monkeypatch.setattr(S, "run_sweep", interrupted)
    rc, _, err = _run(capsys, "sweep", "twirling", "--out", str(tmp_path / "s"), "--processes", "1")
    assert rc == 130 and "interrupted; 1 finished point(s) kept" in err and "again to resume" in err
