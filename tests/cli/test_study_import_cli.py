"""`aerorep study drag-loss`, `aerorep import`, `build design.ork` and the drag columns of
`aerorep coefficients`, run as a user runs them."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SIMPLE_ORK = ROOT / "tests" / "data" / "ork" / "shapes.ork"
MOTORS = ROOT / "tests" / "data" / "motors"
DRAG_KEYS = {"CD", "CD_friction", "CD_pressure", "CD_wave", "CD_base", "CD_fins", "CD_induced"}


def run(*args, cwd=ROOT):
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    return subprocess.run([sys.executable, "-m", "aerorep.cli", *args], capture_output=True,
                          text=True, env=env, cwd=cwd, check=False)


def test_coefficients_have_the_drag_columns_and_power_on_lowers_base_drag():
    off = json.loads(run("coefficients", "vehicles/hpr_k650.yaml", "--mach", "0.5,2").stdout)
    on = json.loads(run("coefficients", "vehicles/hpr_k650.yaml", "--mach", "0.5,2",
                        "--power-on").stdout)
    assert DRAG_KEYS <= set(off[0])
    for a, b in zip(off, on):
        total = a["CD_friction"] + a["CD_pressure"] + a["CD_wave"] + a["CD_base"] + a["CD_induced"]
        assert a["CD"] == pytest.approx(total, rel=1e-9)  # the documented sum
        assert b["CD_base"] < a["CD_base"]  # the jet fills part of the base
        assert b["CD_friction"] == a["CD_friction"]


def test_drag_loss_json_contract_for_the_chapter_case():
    done = run("study", "drag-loss", "vehicles/chapter14_fig14_8.yaml", "--psi0", "1.5:10:6",
               "--K", "0:30:4", "--format", "json")
    assert done.returncode == 0, done.stderr
    data = json.loads(done.stdout)
    assert data["psi0"] == pytest.approx([1.5, 3.2, 4.9, 6.6, 8.3, 10.0])
    assert data["K_m2_per_MN"] == pytest.approx([0, 10, 20, 30])
    assert len(data["culmination_altitude_m"]) == 4
    assert all(len(row) == 6 for row in data["culmination_altitude_m"])
    assert len(data["optimum_psi0"]) == len(data["impulsive_shot_altitude_m"]) == 4
    # more drag, lower culmination at every psi0 (14.4)
    rows = data["culmination_altitude_m"]
    assert all(rows[i][j] > rows[i + 1][j] for i in range(3) for j in range(6))


def test_drag_loss_text_shows_the_grid_it_was_asked_for():
    """The text form prints the culmination altitude of every (psi0, K) of the grid, the
    same numbers as the JSON form, then the optimum and impulsive shot of each K."""
    args = ("study", "drag-loss", "vehicles/chapter14_fig14_8.yaml", "--psi0", "1.5:10:6",
            "--K", "0:30:4")
    data = json.loads(run(*args, "--format", "json").stdout)
    text = run(*args).stdout.splitlines()
    grid = [line.split() for line in text[2:8]]
    assert [float(row[0]) for row in grid] == pytest.approx(data["psi0"])
    for j, row in enumerate(grid):
        for i, cell in enumerate(row[1:]):
            assert float(cell) == pytest.approx(data["culmination_altitude_m"][i][j] / 1e3,
                                                rel=1e-3)
    other = run("study", "drag-loss", "vehicles/chapter14_fig14_8.yaml", "--psi0", "2:3:2",
                "--K", "0:30:4").stdout
    assert other != "\n".join(text) + "\n"


def test_drag_loss_bad_range_is_a_clear_error():
    done = run("study", "drag-loss", "vehicles/hpr_k650.yaml", "--K", "0:30:x")
    assert done.returncode == 2
    assert "--K" in done.stderr and "Traceback" not in done.stderr


def test_import_writes_a_vehicle_file_that_checks(tmp_path):
    out = tmp_path / "imported.yaml"
    done = run("import", str(SIMPLE_ORK), "-o", str(out), "--motor-dir", str(MOTORS))
    assert done.returncode == 0, done.stderr
    assert out.is_file()
    again = run("import", str(SIMPLE_ORK), "-o", str(out))
    assert again.returncode == 2 and "--force" in again.stderr  # never overwritten silently


def test_import_refuses_a_file_that_is_not_openrocket(tmp_path):
    bad = tmp_path / "junk.ork"
    bad.write_bytes(b"\x00\x01 not a zip and not xml")
    done = run("import", str(bad))
    assert done.returncode == 2
    assert "junk.ork" in done.stderr and "Traceback" not in done.stderr


def test_build_an_ork_design_directly(tmp_path):
    design = tmp_path / "design.ork"
    shutil.copy(SIMPLE_ORK, design)
    done = run("build", str(design), "-o", str(tmp_path / "report"), "--no-pdf", "-q",
               "--motor-dir", str(MOTORS))
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "report" / "index.html").is_file()


def test_fly_json_has_the_summary_keys():
    done = run("fly", "vehicles/model_rocket.yaml", "--format", "json")
    assert done.returncode == 0, done.stderr
    data = json.loads(done.stdout)
    for key in ("apogee_m", "max_mach", "max_speed_m_s", "rail_exit_speed_m_s",
                "burnout_time_s", "time_to_apogee_s"):
        assert isinstance(data[key], float) and data[key] > 0, key
    assert set(data["static_margin_cal"]) >= {"rail_exit", "burnout", "min", "max"}
    assert data["static_margin_cal"]["min"] <= data["static_margin_cal"]["max"]
    for point in ("rail_exit", "burnout", "max_q"):
        sp = data["short_period"][point]
        assert {"natural_frequency_rad_s", "damping_ratio", "time_to_half_s", "period_s"} <= set(sp)
    assert data["roll_resonance"] == []  # no fin cant
    assert data["time_to_apogee_s"] > data["burnout_time_s"]


def test_sweep_writes_table_and_plots(tmp_path):
    out = tmp_path / "sweep"
    done = run("sweep", "vehicles/model_rocket.yaml", "--vary", "fins[0].span=0.03:0.06:3",
               "-q", "--format", "json", "-o", str(out))
    assert done.returncode == 0, done.stderr
    rows = json.loads(done.stdout)
    assert [r["fins[0].span"] for r in rows] == pytest.approx([0.03, 0.045, 0.06])
    margins = [r["static_margin_min_cal"] for r in rows]
    assert margins == sorted(margins)  # more fin span, more margin
    assert {p.name for p in out.iterdir()} == {"index.html", "sweep.csv", "sweep.json"}
    assert (out / "index.html").read_text().count("<svg") == 2


def test_multistage_ork_builds_as_a_stack_with_the_openrocket_comparison(tmp_path):
    """rasaero-02 (two stages, no motor files): each stage's motor rebuilt from OpenRocket's
    stored burn of that stage, the stack flown stage by stage, compared while it is whole."""
    design = ROOT / "tests" / "data" / "openrocket-examples" / "rasaero-02.Two-stage.ork"
    out = tmp_path / "r"
    done = run("build", str(design), "-o", str(out), "--no-pdf", "-q")
    assert done.returncode == 0, done.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert len(summary["configurations"]) == 2
    assert summary["apogee_m"] > 0
    points = summary["openrocket_comparison"]
    assert points and all(p["time_s"] < summary["stage2_separation_time_s"]
                          if "stage2_separation_time_s" in summary else True for p in points)
    assert "rebuilt from OpenRocket's stored burn" in done.stderr


def test_three_stage_ork_loads_as_a_stack():
    """Its upper stages' motors are rebuilt from OpenRocket's stored burns; the stages
    file's dry masses hold no case for them (no motor file found), so the rebuilt motor
    files carry none: with a case, stage 2's 17 g dry mass was below its motor's 39 g
    case, the stack was refused and the top stage flown alone."""
    design = ROOT / "tests" / "data" / "openrocket-examples" / "Three stage low power rocket.ork"
    done = run("check", str(design))
    assert done.returncode == 0, done.stderr
    assert "3 stages, 3 configurations" in done.stdout
    assert "could not be flown as a stack" not in done.stderr
