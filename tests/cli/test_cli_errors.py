"""The ``aerorep`` command run as a user runs it: exit codes, messages, and what a
failed build leaves on disk (nothing)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
VEHICLES = ROOT / "vehicles"
GOOD = VEHICLES / "model_rocket.yaml"


def run(*args: str, cwd: Path = ROOT, timeout: float = 600) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(ROOT / "src"), env.get("PYTHONPATH"))
                                        if p)
    return subprocess.run([sys.executable, "-m", "aerorep.cli", *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=timeout)


def good_text() -> str:
    return GOOD.read_text(encoding="utf-8")


def swapped(old: str, new: str) -> str:
    text = good_text()
    assert text.count(old) == 1, old
    return text.replace(old, new)


# (id, vehicle file text, key path in the message, a word of the message)
BAD = [
    ("negative-span", swapped("span: 50 mm", "span: -50 mm"), "fins[0].span", "positive"),
    ("unknown-key", swapped("  span: 50 mm", "  span: 50 mm\n    spam: 1"), "fins[0].spam",
     "did you mean 'span'"),
    ("cg-outside", swapped("dry_cg: 0.165 m", "dry_cg: 3 m"), "mass.dry_cg",
     "outside the vehicle"),
    ("elevation-radians", swapped("elevation: 90 deg", "elevation: 90"), "launch.elevation",
     "did you mean '90 deg'"),
    ("duplicate-key", swapped("  dry_cg: 0.165 m", "  dry_cg: 0.165 m\n  dry_cg: 0.2 m"),
     "mass.dry_cg", "appears twice"),
    ("power-tower", swapped("dry_mass: 45 g", "dry_mass: 9**9**9 g"), "mass.dry_mass",
     "cannot read"),
    # passed check, then failed in flight without a key, or flew silently wrong (fuzzing)
    ("huge-dry-mass", swapped("dry_mass: 45 g", "dry_mass: 1e308 kg"), "mass.dry_mass",
     "up to 1e+07 kg"),
    ("huge-inertia", swapped("dry_pitch_inertia: 2.9e-4 kg m^2",
                             "dry_pitch_inertia: 1e308 kg m^2"), "mass.dry_pitch_inertia",
     "which no mass on the vehicle reaches"),
    ("tiny-specific-impulse", swapped("propellant_mass: 10.8 g", "propellant_mass: 5 kg"),
     "motor.propellant_mass", "a specific impulse of 10 to 1000 s"),
    ("instant-burn", swapped("thrust: 5.4 N\n  burn_time: 1.85 s",
                             "thrust: 1e6 N\n  burn_time: 1e-5 s"), "motor.burn_time",
     "at least 1 ms"),
]


def _line(text: str, fragment: str) -> int:
    return next(i + 1 for i, line in enumerate(text.splitlines()) if fragment in line)


@pytest.mark.parametrize("text, key, word", [case[1:] for case in BAD],
                         ids=[case[0] for case in BAD])
def test_check_bad_file_exits_2(tmp_path, text, key, word):
    path = tmp_path / "bad.yaml"
    path.write_text(text, encoding="utf-8")
    result = run("check", str(path))
    assert result.returncode == 2, result.stderr
    assert result.stdout == ""
    assert result.stderr.startswith("aerorep: error: "), result.stderr
    assert f"{path}:" in result.stderr
    assert f": {key}: " in result.stderr
    assert word in result.stderr
    assert "Traceback" not in result.stderr


def test_check_reports_the_line(tmp_path):
    text = swapped("span: 50 mm", "span: 3 kg")
    path = tmp_path / "bad.yaml"
    path.write_text(text, encoding="utf-8")
    result = run("check", str(path))
    assert result.returncode == 2
    assert f"{path}:{_line(text, 'span: 3 kg')}: fins[0].span: '3 kg' is not a length" \
        in result.stderr


@pytest.mark.parametrize("content", [b"", b"\xff\xfe not utf-8", b"- a list\n", b"a: [1,\n"],
                         ids=["empty", "not-utf8", "list", "syntax"])
def test_check_unreadable_file_exits_2(tmp_path, content):
    path = tmp_path / "bad.yaml"
    path.write_bytes(content)
    result = run("check", str(path))
    assert result.returncode == 2, result.stderr
    assert result.stderr.startswith(f"aerorep: error: {path}")
    assert "Traceback" not in result.stderr


def test_check_missing_file_exits_2(tmp_path):
    result = run("check", str(tmp_path / "nope.yaml"))
    assert result.returncode == 2
    assert "file not found" in result.stderr
    assert "Traceback" not in result.stderr


@pytest.mark.parametrize("path", sorted(VEHICLES.glob("*.yaml")), ids=lambda p: p.name)
def test_check_good_files_exit_0(path, tmp_path):
    # run from elsewhere: the motor file is found relative to the vehicle file
    result = run("check", str(path), cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith(f"{path}: ok")
    assert result.stderr == ""


def test_check_json(tmp_path):
    result = run("check", "--format", "json", str(GOOD))
    assert result.returncode == 0, result.stderr
    info = json.loads(result.stdout)
    assert info["ok"] is True and info["vehicle"] == "Alpha III model rocket"
    assert len(info["input_sha256"]) == 64


def test_check_json_of_a_bad_file(tmp_path):
    # a script that asked for JSON gets the error as JSON on stdout, exit 2, and the
    # message on stderr as always
    path = tmp_path / "bad.yaml"
    path.write_text(swapped("span: 50 mm", "span: -50 mm"))
    result = run("check", "--format", "json", str(path))
    assert result.returncode == 2
    info = json.loads(result.stdout)
    assert info["ok"] is False and info["key"] == "fins[0].span"
    assert info["line"] is not None and "positive" in info["problem"]
    assert "fins[0].span" in result.stderr


def test_build_bad_file_leaves_nothing(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(swapped("span: 50 mm", "span: 0 mm"), encoding="utf-8")
    result = run("build", str(bad), "-o", str(tmp_path / "out"), "--no-pdf", cwd=tmp_path)
    assert result.returncode == 2, result.stderr
    assert "fins[0].span" in result.stderr
    assert "Traceback" not in result.stderr
    assert not (tmp_path / "out").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.yaml"]  # no stray temp folders


def test_build_refuses_a_folder_that_is_not_a_report(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    keep = out / "thesis.tex"
    keep.write_text("my thesis\n", encoding="utf-8")
    before = keep.stat().st_mtime_ns
    result = run("build", str(GOOD), "-o", str(out), "--no-pdf", cwd=tmp_path)
    assert result.returncode == 2, result.stderr
    assert "aerorep: error:" in result.stderr
    assert "Traceback" not in result.stderr
    assert sorted(p.name for p in out.iterdir()) == ["thesis.tex"]
    assert keep.read_text(encoding="utf-8") == "my thesis\n"
    assert keep.stat().st_mtime_ns == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]  # no stray temp folders


def test_build_no_pdf_writes_html_and_json_only(tmp_path):
    out = tmp_path / "out"
    result = run("build", str(GOOD), "-o", str(out), "--no-pdf", "--quiet", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert sorted(p.name for p in out.iterdir()) == [
        "coefficients.csv", "drag.csv", "drag_power_off.csv", "drag_power_on.csv", "index.html",
        "motor_thrust.csv", "rocketpy_flight.py", "summary.json", "trajectory.csv"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]
    json.loads((out / "summary.json").read_text(encoding="utf-8"))
    assert "<html" in (out / "index.html").read_text(encoding="utf-8").lower()


# command-line arguments the file system or the limits refuse: exit 2 with a message that
# names the path or the option, never "internal error" (found by fuzzing the CLI)
@pytest.mark.parametrize("args, words", [
    (("fly", str(GOOD), "--csv", "/nonexistent/folder/t.csv"), "/nonexistent/folder"),
    (("fly", str(GOOD), "--csv", str(VEHICLES)), "Is a directory"),
    (("study", "drag-loss", str(GOOD), "--psi0", "1.5:10:100000000"),
     "--psi0: count must be from 1 to 2000"),
    (("fly", str(GOOD), "--csv", "/dev/full"), "No space left on device while writing"),
], ids=["csv-in-a-missing-folder", "csv-onto-a-folder", "range-too-long", "full-disk"])
def test_bad_paths_and_sizes_exit_2(args, words):
    if "/dev/full" in args and not Path("/dev/full").exists():
        pytest.skip("no /dev/full on this system")
    result = run(*args)
    assert result.returncode == 2, result.stderr
    assert "internal error" not in result.stderr
    assert words in result.stderr


@pytest.mark.parametrize("extra, words", [
    (("-n", "100000000"), "-n: must be from 1 to 100,000"),
    (("-n", "2", "--seed", "-1"), "--seed: must be 0 or more"),
    (("-n", "2", "-o", str(GOOD)), "-o: is a file, not a folder"),
], ids=["too-many-cases", "negative-seed", "output-is-a-file"])
def test_dispersion_arguments_are_checked_before_flying(extra, words):
    result = run("dispersion", str(VEHICLES / "hpr_k650.yaml"), *extra)
    assert result.returncode == 2, result.stderr
    assert words in result.stderr
    assert "dispersion: 100%" not in result.stderr  # refused before any case is flown


def test_motor_command_warns_of_an_impossible_specific_impulse(tmp_path):
    # it shows what the file says, and warns that a vehicle file would refuse it
    eng = tmp_path / "huge.eng"
    eng.write_text("H1 29 124 0 0.1 0.2 Test\n0.1 1e9\n0.5 10\n0.6 0\n")
    result = run("motor", str(eng))
    assert result.returncode == 0, result.stderr
    assert "specific_impulse_s" in result.stdout
    assert "warning: a specific impulse of" in result.stderr
    ok = run("motor", str(VEHICLES / "motors" / "valkyrie.eng"))
    assert ok.returncode == 0 and "warning" not in ok.stderr


def test_motor_command_reads_a_rocksim_file_as_the_vehicle_file_does(tmp_path):
    # `aerorep motor` used to read every file as RASP text: a real .rse failed on its
    # "header", and RASP text named .rse was accepted here but refused by thrust_curve
    from aerorep.io.vehicle_yaml import load_vehicle

    rse = ROOT / "tests" / "data" / "rse" / "AeroTech_K828FJ.rse"
    result = run("motor", str(rse), "--format", "json")
    assert result.returncode == 0, result.stderr
    info = json.loads(result.stdout)
    vehicle_file = tmp_path / "v.yaml"
    vehicle_file.write_text(
        (VEHICLES / "hpr_k650.yaml").read_text(encoding="utf-8").replace(
            "thrust_curve: motors/valkyrie.eng", f"thrust_curve: {rse}"), encoding="utf-8")
    motor = load_vehicle(vehicle_file).motor
    assert info["designation"] == motor.designation == "K828FJ"
    assert info["total_impulse_n_s"] == pytest.approx(motor.total_impulse, rel=1e-12)
    disguised = tmp_path / "valkyrie.rse"
    disguised.write_bytes((VEHICLES / "motors" / "valkyrie.eng").read_bytes())
    refused = run("motor", str(disguised))
    assert refused.returncode == 2
    assert "valkyrie.rse" in refused.stderr and "RockSim" in refused.stderr


def test_dispersion_does_not_write_into_a_folder_of_other_files(tmp_path):
    # build refuses a folder that is not a report; dispersion now does too
    folder = tmp_path / "notes"
    folder.mkdir()
    (folder / "notes.txt").write_text("mine")
    result = run("dispersion", str(VEHICLES / "hpr_k650.yaml"), "-n", "2", "-o", str(folder))
    assert result.returncode == 2
    assert "holds other files (notes.txt)" in result.stderr
    assert sorted(p.name for p in folder.iterdir()) == ["notes.txt"]


# ---------------------------------------------------------------- second fuzzing round
ORK = ROOT / "tests" / "data" / "openrocket-examples"  # OpenRocket's examples (SOURCE.md)
SIMPLE_ORK = ORK / "A simple model rocket.ork"


def test_drag_loss_study_of_a_stages_file_is_of_configuration_1():
    # was "internal error: 'Stack' object has no attribute 'drag'"
    result = run("study", "drag-loss", str(VEHICLES / "two_stage.yaml"), "--format", "json",
                 "--psi0", "2:10:3", "--K", "0:30:2")
    assert result.returncode == 0, result.stderr
    assert "configuration 1, the whole stack on the first motor" in result.stderr
    assert json.loads(result.stdout)["K_m2_per_MN"] == [0.0, 30.0]


@pytest.mark.parametrize("options, words", [
    (["--psi0", "1.5:10:2000", "--K", "0:30:2000"], "--psi0: with --K makes a grid of"),
    (["--psi0", "0:10:5"], "--psi0: starts at 0"),
    (["--K", "-5"], "--K: starts at -5 m^2/MN"),
    (["--K", "0:1e9:3"], "--K: reaches 1e+09 m^2/MN"),
], ids=["grid-too-large", "zero-psi0", "negative-K", "huge-K"])
def test_drag_loss_study_options_name_the_option(options, words):
    result = run("study", "drag-loss", str(GOOD), *options)
    assert result.returncode == 2, result.stderr
    assert words in result.stderr


def test_output_files_never_replace_an_input_or_a_special_file(tmp_path):
    vehicle = tmp_path / "v.yaml"
    vehicle.write_text(good_text(), encoding="utf-8")
    before = vehicle.read_bytes()
    result = run("fly", str(vehicle), "--csv", str(vehicle))
    assert result.returncode == 2
    assert "--csv: is an input of this command" in result.stderr
    assert vehicle.read_bytes() == before
    # nor the motor file the vehicle file names (a second read found that one open)
    hpr = tmp_path / "hpr.yaml"
    hpr.write_text((VEHICLES / "hpr_k650.yaml").read_text(encoding="utf-8").replace(
        "thrust_curve: motors/valkyrie.eng", "thrust_curve: valkyrie.eng"), encoding="utf-8")
    eng = tmp_path / "valkyrie.eng"
    eng.write_bytes((VEHICLES / "motors" / "valkyrie.eng").read_bytes())
    motor = run("fly", str(hpr), "--csv", str(eng))
    assert motor.returncode == 2 and "is an input of this command" in motor.stderr
    assert eng.read_bytes() == (VEHICLES / "motors" / "valkyrie.eng").read_bytes()
    missing = run("fly", str(vehicle), "--csv", str(tmp_path / "nope" / "t.csv"))
    assert missing.returncode == 2 and "not an existing folder" in missing.stderr


def test_import_output_checks(tmp_path):
    design = tmp_path / "simple.ork"
    design.write_bytes(SIMPLE_ORK.read_bytes())
    itself = run("import", str(design), "-o", str(design), "--force")
    assert itself.returncode == 2 and "is an input of this command" in itself.stderr
    assert design.read_bytes() == SIMPLE_ORK.read_bytes()
    nowhere = run("import", str(design), "-o", str(tmp_path / "no" / "dir" / "x.yaml"))
    assert nowhere.returncode == 2 and "not an existing folder" in nowhere.stderr
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    special = run("import", str(design), "-o", str(fifo), "--force")
    assert special.returncode == 2 and "is not a regular file" in special.stderr
    assert fifo.is_fifo()
    no_dir = run("import", str(design), "--motor-dir", str(tmp_path / "absent"))
    assert no_dir.returncode == 2
    assert "--motor-dir: is not an existing folder" in no_dir.stderr


def test_motor_command_refuses_a_device():
    # /dev/zero has size 0 on disk: it was read until memory ran out
    result = run("motor", "/dev/zero", timeout=60)
    assert result.returncode == 2
    assert "/dev/zero: is not a regular file" in result.stderr


def test_bad_ork_value_is_named_in_the_design_not_a_temporary_file(tmp_path):
    import zipfile

    with zipfile.ZipFile(SIMPLE_ORK) as source:
        xml = source.read("rocket.ork").decode("utf-8")
    assert xml.count("<height>0.03<") == 1
    design = tmp_path / "huge-fins.ork"
    with zipfile.ZipFile(design, "w") as target:
        target.writestr("rocket.ork", xml.replace("<height>0.03<", "<height>1000<"))
    result = run("coefficients", str(design), "--mach", "0.3")
    assert result.returncode == 2, result.stderr
    assert f"error: {design}: fins[0].span: in the vehicle file imported from it" \
        in result.stderr
    assert "aerorep-ork-" not in result.stderr


def test_stages_file_in_flow_style_is_a_stack(tmp_path):
    import shutil

    import yaml

    shutil.copytree(VEHICLES / "motors", tmp_path / "motors")
    data = yaml.safe_load((VEHICLES / "two_stage.yaml").read_text(encoding="utf-8"))
    flow = tmp_path / "flow.yaml"
    flow.write_text(yaml.safe_dump(data, default_flow_style=True), encoding="utf-8")
    result = run("check", str(flow))
    assert result.returncode == 0, result.stderr
    assert "2 stages" in result.stdout
    refused = run("diff", str(VEHICLES / "two_stage.yaml"), str(VEHICLES / "two_stage.yaml"),
                  "-o", str(tmp_path / "d"))
    assert refused.returncode == 2
    assert "expected a single-stage vehicle file" in refused.stderr


def test_fly_flies_a_multi_stage_openrocket_design():
    # was "internal error: 'Stack' object has no attribute 'motor'"
    result = run("fly", str(ORK / "Two stage high power rocket.ork"), "--format", "json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["configurations_flown"] == 2
    assert data["apogee_m"] > 0


def test_an_openrocket_design_where_a_vehicle_file_belongs_says_so(tmp_path):
    # was "is not UTF-8 text (byte 10)"
    result = run("diff", str(SIMPLE_ORK), str(GOOD), "-o", str(tmp_path / "d"))
    assert result.returncode == 2
    assert "is an OpenRocket design (.ork), not a vehicle file" in result.stderr
    assert "aerorep import" in result.stderr


def test_a_file_not_in_utf8_names_the_line(tmp_path):
    path = tmp_path / "latin1.yaml"
    path.write_bytes(good_text().replace("Alpha III", "Alpha \xe9").encode("latin-1"))
    result = run("check", str(path))
    assert result.returncode == 2
    assert "is not UTF-8 text (byte" in result.stderr and ", line " in result.stderr
    assert "saved as UTF-8" in result.stderr


def test_a_control_character_is_named_with_its_line(tmp_path):
    path = tmp_path / "nul.yaml"
    path.write_text(good_text().replace("name: Alpha III", "name: Alpha\x00 III"),
                    encoding="utf-8")
    result = run("check", str(path))
    assert result.returncode == 2
    assert f"{path}:4: holds the control character #x0000" in result.stderr
    assert "<unicode string>" not in result.stderr


def test_a_key_that_is_not_a_name_is_named_with_its_line(tmp_path):
    path = tmp_path / "k.yaml"
    text = good_text() + "42: x\n"
    path.write_text(text, encoding="utf-8")
    result = run("check", str(path))
    assert result.returncode == 2
    assert f"{path}:{len(text.splitlines())}: has a key 42 that is not a name" in result.stderr


def test_a_flight_past_the_end_of_its_drag_table_warns(tmp_path):
    """A drag table that stops short of the flight's Mach number is held at its last C_D:
    aerorep fly says so on stderr (and the report's section 'Flight' lists it)."""
    (tmp_path / "cd.csv").write_text("mach,cd\n0.0,0.5\n0.1,0.5\n", encoding="utf-8")
    vehicle = tmp_path / "v.yaml"
    vehicle.write_text(good_text().replace("launch:", "drag: {table: cd.csv}\nlaunch:", 1),
                       encoding="utf-8")
    result = run("fly", str(vehicle))
    assert result.returncode == 0, result.stderr
    assert "warning: Mach" in result.stderr
    assert "exceeds the vehicle file's drag table (to Mach 0.1)" in result.stderr
    json.loads(result.stdout)  # stdout stays the summary alone


def test_a_sweep_value_that_is_not_finite_is_refused_by_name():
    result = run("sweep", "-q", "--vary", "fins[0].span=nan:0.06:2", str(GOOD))
    assert result.returncode == 2, result.stderr
    assert "fins[0].span: must be finite, got 'nan'" in result.stderr


def test_a_csv_output_never_replaces_a_vehicle_file(tmp_path):
    other = tmp_path / "other.yaml"
    other.write_text(good_text(), encoding="utf-8")
    result = run("fly", str(GOOD), "--csv", str(other))
    assert result.returncode == 2, result.stderr
    assert "--csv" in result.stderr and "not replaced" in result.stderr
    assert other.read_text(encoding="utf-8") == good_text()
