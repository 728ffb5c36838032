"""`aerorep coefficients` as a user runs it: every example, JSON and CSV, bad arguments."""

import io
import json
import os
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = sorted((ROOT / "vehicles").glob("*.yaml"))
KEYS = {"mach", "alpha_deg", "CN", "CN_alpha", "x_cp", "Cm_alpha", "Cm_q"}


def run(*args):
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    return subprocess.run([sys.executable, "-m", "aerorep.cli", *args], capture_output=True,
                          text=True, env=env, cwd=ROOT, check=False)


@pytest.mark.parametrize("path", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_json_rows_for_every_example(path):
    done = run("coefficients", str(path), "--mach", "0.3,0.8,2.0", "--alpha", "0,4")
    assert done.returncode == 0, done.stderr
    rows = json.loads(done.stdout)
    assert len(rows) == 6
    assert KEYS <= set(rows[0])
    assert {"CN_alpha_nose", "x_cp_nose", "CN_alpha_fins_0", "x_cp_fins_0"} <= set(rows[0])
    for row in rows:
        assert row["CN_alpha"] > 0
        assert 0 < row["x_cp"] < 10
        assert (row["CN"] == 0) == (row["alpha_deg"] == 0)


def test_csv_and_openrocket_compatible_alpha_iii():
    """The model rocket is the Alpha III of OpenRocket's unit tests (26.146933/rad at M 0.3,
    3 fins, shared/reference/alpha-iii/CASE.md): the OpenRocket method set reproduces it."""
    done = run("coefficients", "vehicles/model_rocket.yaml", "--mach", "0.3",
               "--openrocket-compatible", "--format", "csv")
    assert done.returncode == 0, done.stderr
    frame = pd.read_csv(io.StringIO(done.stdout))
    assert frame["CN_alpha"].iloc[0] == pytest.approx(26.146933, rel=1e-4)
    assert frame["x_np"].iloc[0] == pytest.approx(0.2235154, rel=2e-3)


@pytest.mark.parametrize("alpha", ["-4,0,4", "-.5,0.5", "-4"])
def test_a_list_may_start_with_a_negative_angle(alpha):
    """argparse takes "-4,0,4" for an option; the CLI reads it as --alpha's value, and the
    symmetric body answers with C_N odd in alpha."""
    done = run("coefficients", "vehicles/hpr_k650.yaml", "--mach", "0.5", "--alpha", alpha)
    assert done.returncode == 0, done.stderr
    rows = json.loads(done.stdout)
    assert [r["alpha_deg"] for r in rows] == [float(a) for a in alpha.split(",")]
    by_alpha = {r["alpha_deg"]: r["CN"] for r in rows}
    for a, cn in by_alpha.items():
        if -a in by_alpha:
            assert cn == pytest.approx(-by_alpha[-a], rel=1e-12)


def test_a_negative_angle_outside_the_range_is_refused_by_name():
    done = run("coefficients", "vehicles/hpr_k650.yaml", "--alpha", "-45,0")
    assert done.returncode == 2
    assert "--alpha: -45 is outside -30 to 30" in done.stderr


def test_cg_moves_the_moment_not_the_force():
    a = json.loads(run("coefficients", "vehicles/hpr_k650.yaml", "--mach", "0.5",
                       "--cg", "1.0").stdout)[0]
    b = json.loads(run("coefficients", "vehicles/hpr_k650.yaml", "--mach", "0.5",
                       "--cg", "1.3").stdout)[0]
    assert a["CN_alpha"] == b["CN_alpha"]
    d = 0.098
    assert a["Cm_alpha"] == pytest.approx(a["CN_alpha"] * (1.0 - a["x_np"]) / d, rel=1e-9)
    assert b["Cm_alpha"] > a["Cm_alpha"]


def test_cg_takes_a_length_with_its_unit():
    metres = json.loads(run("coefficients", "vehicles/hpr_k650.yaml", "--mach", "0.5",
                            "--cg", "1.25").stdout)[0]
    millimetres = json.loads(run("coefficients", "vehicles/hpr_k650.yaml", "--mach", "0.5",
                                 "--cg", "1250 mm").stdout)[0]
    assert millimetres["Cm_alpha"] == pytest.approx(metres["Cm_alpha"], rel=1e-12)
    done = run("coefficients", "vehicles/hpr_k650.yaml", "--mach", "0.5", "--cg", "5 kg")
    assert done.returncode == 2 and "--cg: '5 kg' is not a length" in done.stderr
    done = run("coefficients", "vehicles/hpr_k650.yaml", "--mach", "0.5", "--cg", "9")
    assert done.returncode == 2
    assert "outside the vehicle" in done.stderr and "expected a position" in done.stderr


@pytest.mark.parametrize("args", [("--mach", "fast"), ("--mach", "7"), ("--alpha", "45"),
                                  ("--mach", "")])
def test_bad_arguments_exit_2_without_traceback(args):
    done = run("coefficients", "vehicles/hpr_k650.yaml", *args)
    assert done.returncode == 2
    assert "aerorep: error:" in done.stderr and "Traceback" not in done.stderr


@pytest.mark.parametrize("option, value, words", [
    ("--mach", "-1", "--mach: -1 is outside 0 to 6"),
    ("--mach", "0.3,,0.5", "--mach: has an empty item"),
    ("--alpha", "95", "--alpha: 95 is outside -30 to 30"),
    ("--alpha", "4 deg", "plain numbers, no units"),
])
def test_bad_lists_name_the_option_and_its_range(capsys, option, value, words):
    from aerorep.cli import main

    code = main(["coefficients", str(ROOT / "vehicles" / "model_rocket.yaml"), option, value])
    assert code == 2
    assert words in capsys.readouterr().err


def test_motor_dir_with_a_vehicle_file_is_not_silently_ignored():
    """--motor-dir finds the motor of an .ork design; a vehicle file names its own motor, so
    the option is reported as ignored (the table is the same as without it)."""
    plain = run("coefficients", "vehicles/hpr_k650.yaml", "--mach", "0.5")
    given = run("coefficients", "vehicles/hpr_k650.yaml", "--mach", "0.5", "--motor-dir", "vehicles")
    assert given.returncode == 0, given.stderr
    assert given.stdout == plain.stdout
    assert "--motor-dir is ignored" in given.stderr and "motor.thrust_curve" in given.stderr
    assert "--motor-dir" not in plain.stderr
