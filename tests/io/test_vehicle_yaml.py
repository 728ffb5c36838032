"""Tests of the vehicle-file loader: good files load with the right SI values,
bad files fail with an :class:`InputError` that names the file, the line, the
key path (``fins[0].span``) and the problem.

Bad files are made from a valid base (the HPR example with a constant-thrust
motor, so it needs no motor file) by setting or deleting one key path; the
expected line is found independently by walking the YAML node tree of the
written file (the line of the key, or of the nearest enclosing key when the
key itself is missing).
"""

from __future__ import annotations

import copy
import math
import shutil
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from aerorep.errors import InputError, MotorFileError
from aerorep.io.vehicle_yaml import load_vehicle
from aerorep.io.yaml_source import MAX_FILE_BYTES
from aerorep.vehicle.model import Vehicle

ROOT = Path(__file__).resolve().parents[2]
VEHICLES = ROOT / "vehicles"
ENG = VEHICLES / "motors" / "valkyrie.eng"
#: Propellant and loaded mass from the header of valkyrie.eng [kg].
ENG_PROPELLANT, ENG_TOTAL = 0.93206, 1.57696

HPR = yaml.safe_load((VEHICLES / "hpr_k650.yaml").read_text(encoding="utf-8"))

#: The HPR example with a constant-thrust motor: needs no other file.
BASE = copy.deepcopy(HPR)
BASE["motor"] = {
    "designation": "K650 as constant thrust",
    "thrust": "650 N",
    "burn_time": "3.07 s",
    "propellant_mass": "0.932 kg",
    "propellant_cg": "1.816 m",
    "grain_length": "488 mm",
    "grain_diameter": "54 mm",
    "nozzle_exit": "2.06 m",
    "thrust_misalignment": "0.1 deg",
}
#: The HPR example as shipped: motor from ``motors/valkyrie.eng`` (copied beside the file).
BASE_ENG = copy.deepcopy(HPR)

DELETE = object()  # a modification value: remove the key


# ---------------------------------------------------------------------------
# helpers
# ---------------------------------------------------------------------------
def modified(base: dict, changes: dict) -> dict:
    """A deep copy of ``base`` with ``{key path tuple: value or DELETE}`` applied."""
    data = copy.deepcopy(base)
    for path, value in changes.items():
        node = data
        for part in path[:-1]:
            node = node[part]
        if value is DELETE:
            del node[path[-1]]
        else:
            node[path[-1]] = copy.deepcopy(value)
    return data


class _NoAliasDumper(yaml.SafeDumper):
    """Writes a value used twice in full, not as an anchor and an alias."""

    def ignore_aliases(self, data):
        return True


def dump(data) -> str:
    return yaml.dump(data, Dumper=_NoAliasDumper, sort_keys=False, allow_unicode=True)


def line_of(text: str, path: tuple) -> int | None:
    """1-based line of ``path`` in the YAML ``text`` (of its deepest existing prefix)."""
    node = yaml.compose(text, Loader=yaml.SafeLoader)
    line = None
    for part in path:
        if isinstance(node, yaml.MappingNode):
            match = [(k, v) for k, v in node.value if k.value == part]
            if not match:
                break
            key_node, node = match[0]
            line = key_node.start_mark.line + 1
        elif isinstance(node, yaml.SequenceNode) and isinstance(part, int) \
                and part < len(node.value):
            node = node.value[part]
            line = node.start_mark.line + 1
        else:
            break
    return line


def key_path(path: tuple) -> str:
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else ("." if out else "") + part
    return out


@pytest.fixture
def write_vehicle(tmp_path):
    """Write a vehicle file into tmp_path: a dict (dumped with safe_dump) or raw text.

    ``eng=True`` also copies valkyrie.eng to ``tmp_path/motors/``.
    """

    def write(content, *, name="vehicle.yaml", eng=False) -> Path:
        if eng:
            (tmp_path / "motors").mkdir(exist_ok=True)
            shutil.copy(ENG, tmp_path / "motors" / "valkyrie.eng")
        path = tmp_path / name
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            text = content if isinstance(content, str) else dump(content)
            path.write_text(text, encoding="utf-8")
        return path

    return write


def assert_located(exc: InputError, path: Path, key: str | None, line: int | None,
                   words: tuple[str, ...]) -> None:
    """The message reads ``file[:line]: [key: ]problem`` and holds every word."""
    message = str(exc)
    where = f"{path}:{line}" if line is not None else f"{path}"
    head = f"{where}: {key}: " if key else f"{where}: "
    assert message.startswith(head), f"{message!r} does not start with {head!r}"
    assert exc.key == key
    assert exc.line == line
    for word in words:
        assert word.lower() in message.lower(), f"{word!r} not in {message!r}"
    assert "Traceback" not in message


# ---------------------------------------------------------------------------
# bad files made by one modification of the base
# ---------------------------------------------------------------------------
F = ("fins", 0)
NOSE = ("body", 0, "nose")
TUBE = ("body", 1, "tube")
TRANS = ("body", 2, "transition")
NOSE_PART = HPR["body"][0]
TUBE_PART = HPR["body"][1]

# (id, {key path: new value or DELETE}, expected key path, words in the message)
BAD = [
    # non-positive lengths in every part kind and in the fins
    ("nose-length-negative", {NOSE + ("length",): "-0.4 m"}, "body[0].nose.length",
     ("must be positive", "-0.4 m")),
    ("nose-diameter-zero", {NOSE + ("diameter",): 0}, "body[0].nose.diameter", ("positive",)),
    ("tube-length-zero", {TUBE + ("length",): "0 m"}, "body[1].tube.length", ("positive",)),
    ("tube-length-negative-bare", {TUBE + ("length",): -1.6}, "body[1].tube.length",
     ("positive",)),
    ("transition-length-negative", {TRANS + ("length",): "-6 cm"},
     "body[2].transition.length", ("positive",)),
    ("transition-aft-diameter-zero", {TRANS + ("aft_diameter",): "0 mm"},
     "body[2].transition.aft_diameter", ("positive",)),
    ("fin-span-negative", {F + ("span",): "-10 cm"}, "fins[0].span", ("positive",)),
    ("fin-root-chord-zero", {F + ("root_chord",): 0.0}, "fins[0].root_chord", ("positive",)),
    ("fin-tip-chord-negative", {F + ("tip_chord",): "-1 mm"}, "fins[0].tip_chord",
     ("at least 0 m",)),
    ("fin-thickness-negative", {F + ("thickness",): "-4 mm"}, "fins[0].thickness",
     ("at least 0 m",)),
    ("fin-thicker-than-root", {F + ("thickness",): "0.3 m"}, "fins[0].thickness",
     ("not less than the root chord",)),
    ("reference-diameter-negative", {("reference",): {"diameter": "-98 mm"}},
     "reference.diameter", ("positive",)),
    # units
    ("length-in-kg", {TUBE + ("length",): "3 kg"}, "body[1].tube.length",
     ("'3 kg' is not a length", "expected a length")),
    ("mass-in-m", {("mass", "dry_mass"): "6.2 m"}, "mass.dry_mass", ("is not a mass",)),
    ("unit-unknown", {F + ("span",): "10 blorps"}, "fins[0].span",
     ("cannot read '10 blorps'",)),
    ("unit-words", {F + ("span",): "ten cm"}, "fins[0].span", ("cannot read",)),
    ("angle-in-m", {("launch", "elevation"): "85 m"}, "launch.elevation", ("not an angle",)),
    ("power-tower", {("mass", "dry_mass"): "9**9**9 kg"}, "mass.dry_mass",
     ("cannot read", "powers")),
    ("huge-integer", {TUBE + ("length",): 10**400}, "body[1].tube.length", ("too large",)),
    ("length-infinite", {TUBE + ("length",): float("inf")}, "body[1].tube.length",
     ("finite",)),
    ("length-nan", {TUBE + ("length",): float("nan")}, "body[1].tube.length", ("finite",)),
    ("length-overflow-string", {TUBE + ("length",): "1e999 m"}, "body[1].tube.length",
     ("finite",)),
    # unknown keys
    ("unknown-top-key", {("fnis",): []}, "fnis", ("unknown key 'fnis'", "did you mean 'fins'")),
    ("unknown-fin-key", {F + ("spam",): "1 cm"}, "fins[0].spam",
     ("unknown key 'spam'", "did you mean 'span'")),
    ("unknown-mass-key", {("mass", "dry_mas"): "1 kg"}, "mass.dry_mas",
     ("did you mean 'dry_mass'",)),
    ("unknown-part-kind", {("body", 1): {"tub": TUBE_PART["tube"]}}, "body[1].tub",
     ("unknown key 'tub'", "did you mean 'tube'")),
    ("misspelled-nose-shape", {NOSE + ("shape",): "hack"}, "body[0].nose.shape",
     ("'hack' is not a known option", "did you mean 'haack'")),
    ("misspelled-profile", {F + ("profile",): "rounde"}, "fins[0].profile",
     ("did you mean 'rounded'",)),
    ("misspelled-atmosphere", {("environment", "atmosphere"): "us1967"},
     "environment.atmosphere", ("did you mean 'us1976'",)),
    # missing sections and keys; null for a required key
    ("missing-body", {("body",): DELETE}, "body", ("is missing",)),
    ("missing-mass", {("mass",): DELETE}, "mass", ("is missing",)),
    ("missing-motor", {("motor",): DELETE}, "motor", ("is missing",)),
    ("missing-launch", {("launch",): DELETE}, "launch", ("is missing",)),
    ("missing-name", {("name",): DELETE}, "name", ("is missing",)),
    ("missing-dry-cg", {("mass", "dry_cg"): DELETE}, "mass.dry_cg", ("is missing",)),
    ("missing-fin-span", {F + ("span",): DELETE}, "fins[0].span", ("is missing",)),
    ("missing-rail-length", {("launch", "rail_length"): DELETE}, "launch.rail_length",
     ("is missing",)),
    ("missing-propellant-mass", {("motor", "propellant_mass"): DELETE},
     "motor.propellant_mass", ("is missing",)),
    ("missing-grain-diameter", {("motor", "grain_diameter"): DELETE}, "motor.grain_diameter",
     ("is missing", "go together")),
    ("null-dry-mass", {("mass", "dry_mass"): None}, "mass.dry_mass", ("is missing",)),
    ("null-body", {("body",): None}, "body", ("must be a list", "got nothing")),
    ("empty-body", {("body",): []}, "body", ("is empty",)),
    # parts that do not join, nose placement
    ("transition-fore-mismatch", {TRANS + ("fore_diameter",): "90 mm"},
     "body[2].transition.fore_diameter", ("is 0.09 m", "part before it ends at 0.098 m")),
    ("tube-diameter-mismatch", {TUBE + ("diameter",): "100 mm"}, "body[1].tube.diameter",
     ("diameter", "use a transition")),
    ("nose-not-first", {("body",): [TUBE_PART, NOSE_PART]}, "body[0].tube",
     ("must start with a nose",)),
    ("second-nose", {("body",): [NOSE_PART, TUBE_PART, NOSE_PART]}, "body[2].nose",
     ("a nose must be the first body part",)),
    ("body-part-two-kinds", {("body", 1): {"tube": TUBE_PART["tube"], "nose": {}}}, "body[1]",
     ("must be one of nose:, tube: or transition:",)),
    # positions outside the vehicle
    ("fins-past-aft-end", {F + ("leading_edge",): "1.9 m"}, "fins[0].leading_edge",
     ("past the aft end", "2.06 m")),
    ("fin-tip-ahead-of-nose", {F + ("sweep",): "-2 m"}, "fins[0].sweep",
     ("ahead of the nose tip",)),
    ("dry-cg-aft-of-vehicle", {("mass", "dry_cg"): "2.5 m"}, "mass.dry_cg",
     ("outside the vehicle",)),
    ("dry-cg-ahead-of-nose", {("mass", "dry_cg"): "-10 cm"}, "mass.dry_cg",
     ("outside the vehicle",)),
    ("propellant-cg-outside", {("motor", "propellant_cg"): "3 m"}, "motor.propellant_cg",
     ("outside the vehicle",)),
    ("grain-wider-than-body", {("motor", "grain_diameter"): "120 mm"},
     "motor.grain_diameter", ("wider than the body",)),
    ("grain-sticks-out", {("motor", "grain_length"): "1 m"}, "motor.grain_length",
     ("sticks out of the body",)),
    # fin count
    ("fin-count-zero", {F + ("count",): 0}, "fins[0].count", ("from 1 to 64", "got 0")),
    ("fin-count-fraction", {F + ("count",): 2.5}, "fins[0].count",
     ("must be a whole number", "2.5")),
    ("fin-count-huge", {F + ("count",): 10000}, "fins[0].count", ("from 1 to 64", "10000")),
    ("fin-count-word", {F + ("count",): "four"}, "fins[0].count",
     ("must be a whole number", "'four'")),
    ("fin-count-boolean", {F + ("count",): True}, "fins[0].count", ("boolean",)),
    # angles
    ("elevation-bare-85", {("launch", "elevation"): 85}, "launch.elevation",
     ("at most 90 deg", "bare numbers are radians", "did you mean '85 deg'")),
    ("elevation-string-85", {("launch", "elevation"): "85"}, "launch.elevation",
     ("did you mean '85 deg'",)),
    ("elevation-above-vertical", {("launch", "elevation"): "95 deg"}, "launch.elevation",
     ("at most 90 deg",)),
    ("cant-too-large", {F + ("cant",): "20 deg"}, "fins[0].cant", ("at most 15 deg",)),
    ("sweep-and-sweep-angle", {F + ("sweep_angle",): "45 deg"}, "fins[0].sweep_angle",
     ("either sweep or sweep_angle",)),
    ("sweep-angle-too-large", {F + ("sweep",): DELETE, F + ("sweep_angle",): "85 deg"},
     "fins[0].sweep_angle", ("at most 80 deg",)),
    # motor
    ("burn-time-and-isp", {("motor", "isp"): "200 s"}, "motor", ("exactly one of burn_time",)),
    ("thrust-negative", {("motor", "thrust"): "-650 N"}, "motor.thrust", ("positive",)),
    ("thrust-in-kg", {("motor", "thrust"): "65 kg"}, "motor.thrust", ("is not a force",)),
    ("no-thrust", {("motor", "thrust"): DELETE}, "motor", ("no thrust_curve and no thrust",)),
    ("misalignment-negative", {("motor", "thrust_misalignment"): "-1 deg"},
     "motor.thrust_misalignment", ("at least 0 deg",)),
    # nose shape parameters
    ("secant-ogive-without-parameter",
     {NOSE + ("shape",): "secant_ogive", NOSE + ("parameter",): DELETE},
     "body[0].nose.parameter", ("is missing", "needs a parameter")),
    ("parameter-on-conical", {NOSE + ("shape",): "conical"}, "body[0].nose.parameter",
     ("the conical shape takes no parameter",)),
    ("haack-parameter-out-of-range", {NOSE + ("parameter",): 2}, "body[0].nose.parameter",
     ("must be from 0 to 0.666667",)),
    # wrong types
    ("boolean-for-length", {F + ("span",): True}, "fins[0].span",
     ("must be a number or a quantity", "boolean")),
    ("boolean-for-mass", {("mass", "dry_mass"): False}, "mass.dry_mass", ("boolean",)),
    ("list-for-length", {F + ("span",): [0.1, 0.2]}, "fins[0].span", ("got a list",)),
    ("mapping-for-shape", {NOSE + ("shape",): {"haack": 0}}, "body[0].nose.shape",
     ("must be a name", "got a mapping")),
    ("list-for-name", {("name",): ["Kestrel"]}, "name", ("must be a text",)),
    ("name-too-long", {("name",): "K" * 500}, "name", ("500 characters long",)),
    ("fins-not-a-list", {("fins",): {"count": 4}}, "fins", ("must be a list of fin sets",)),
    ("fin-set-not-a-mapping", {("fins",): [4]}, "fins[0]", ("must be a mapping",)),
    ("mass-not-a-mapping", {("mass",): "6.2 kg"}, "mass", ("must be a mapping",)),
    ("reference-a-list", {("reference",): []}, "reference", ("must be a mapping",)),
    ("environment-false", {("environment",): False}, "environment",
     ("must be a mapping", "boolean False")),
    # other sections
    ("static-margin-min-ge-max", {("requirements", "static_margin_min"): 4.0,
                                  ("requirements", "static_margin_max"): 1.5},
     "requirements.static_margin_max", ("not above static_margin_min",)),
    ("static-margin-equal", {("requirements", "static_margin_min"): 2.0,
                             ("requirements", "static_margin_max"): 2.0},
     "requirements.static_margin_max", ("not above",)),
    ("rail-exit-speed-negative", {("requirements", "rail_exit_speed_min"): "-20 m/s"},
     "requirements.rail_exit_speed_min", ("at least 0 m/s",)),
    ("max-q-zero", {("requirements", "max_dynamic_pressure"): "0 kPa"},
     "requirements.max_dynamic_pressure", ("positive",)),
    ("stability-fraction-above-one", {("requirements", "stability_q_fraction"): "150 %"},
     "requirements.stability_q_fraction", ("at most 1", "fraction from 0 to 1")),
    ("stability-fraction-negative", {("requirements", "stability_q_fraction"): -0.1},
     "requirements.stability_q_fraction", ("at least 0",)),
    ("wind-speed-negative", {("environment", "wind", "speed"): "-4 m/s"},
     "environment.wind.speed", ("at least 0 m/s",)),
    ("wind-speed-and-profile",
     {("environment", "wind", "profile"): [{"altitude": 0, "speed": 1},
                                           {"altitude": 9, "speed": 3}]},
     "environment.wind.speed", ("either speed or profile",)),
    ("wind-profile-not-rising",
     {("environment", "wind", "speed"): DELETE,
      ("environment", "wind", "profile"): [{"altitude": "100 m", "speed": "3 m/s"},
                                           {"altitude": "50 m", "speed": "4 m/s"}]},
     "environment.wind.profile[1].altitude", ("must rise from the point before",)),
    ("roughness-too-large", {("surface_roughness",): "2 cm"}, "surface_roughness",
     ("at most 0.01 m",)),
    ("site-altitude-too-high", {("launch", "site_altitude"): "9 km"}, "launch.site_altitude",
     ("at most 8000 m",)),
    ("drag-table-and-fit", {("drag",): {"table": "cd.csv", "fit": {"a": 0.4}}}, "drag",
     ("either a table or a fit",)),
    ("drag-fit-missing-coefficient", {("drag",): {"fit": {"a": 0.4, "c": 0.5, "a_prime": 0.1}}},
     "drag.fit.b_prime", ("is missing",)),
    ("drag-table-missing-file", {("drag",): {"table": "nope.csv"}}, "drag.table",
     ("file 'nope.csv' not found",)),
    # physically impossible, found by fuzzing: refused where they were once flown
    ("fin-span-furlongs", {F + ("span",): "3 furlongs"}, "fins[0].span",
     ("times the body's", "up to 50 body diameters")),
    ("fin-sweep-longer-than-the-body", {F + ("sweep",): "5 m"}, "fins[0].sweep",
     ("longer than the body",)),
    ("constant-thrust-burn-time-zero", {("motor", "burn_time"): "0 s"}, "motor.burn_time",
     ("must be positive",)),
]


def test_bad_cases_are_distinct():
    ids = [case[0] for case in BAD]
    assert len(ids) == len(set(ids))
    texts = [dump(modified(BASE, case[1])) for case in BAD]
    assert len(texts) == len(set(texts)), "two cases write the same file"
    assert len(BAD) >= 25


@pytest.mark.parametrize("changes, key, words", [case[1:] for case in BAD],
                         ids=[case[0] for case in BAD])
def test_bad_vehicle_file(write_vehicle, changes, key, words):
    data = modified(BASE, changes)
    path = write_vehicle(data)
    with pytest.raises(InputError) as info:
        load_vehicle(path)
    path_tuple = tuple(int(p) if p.isdigit() else p
                       for p in key.replace("[", ".").replace("]", "").split("."))
    line = line_of(path.read_text(encoding="utf-8"), path_tuple)
    assert_located(info.value, path, key, line, words)


# bad files that need the .eng motor file beside them
# (id, {key path: value}, expected key path, words)
BAD_ENG = [
    ("thrust-curve-file-missing", {("motor", "thrust_curve"): "motors/nope.eng"},
     "motor.thrust_curve", ("file 'motors/nope.eng' not found",)),
    ("thrust-curve-not-a-path", {("motor", "thrust_curve"): 12}, "motor.thrust_curve",
     ("must be a file path",)),
    ("thrust-curve-is-a-folder", {("motor", "thrust_curve"): "motors"}, "motor.thrust_curve",
     ("'motors' is a folder, not a file",)),
    ("thrust-curve-with-thrust", {("motor", "thrust"): "650 N"}, "motor.thrust",
     ("cannot be given with thrust_curve",)),
    ("propellant-more-than-motor", {("motor", "propellant_mass"): "2 kg"},
     "motor.propellant_mass", ("exceeds total motor mass",)),
    ("grain-length-without-diameter", {("motor", "grain_length"): "0.4 m"},
     "motor.grain_diameter", ("is missing",)),
    # the dry mass includes the empty case: 0.645 kg from the .eng header
    ("dry-mass-below-the-motor-case", {("mass", "dry_mass"): "0.1 kg"}, "mass.dry_mass",
     ("less than the empty motor case alone", "0.6449 kg")),
    ("specific-impulse-impossible", {("motor", "propellant_mass"): "0.001 kg"},
     "motor.propellant_mass", ("specific impulse of", "10 to 1000 s")),
]


@pytest.mark.parametrize("changes, key, words", [case[1:] for case in BAD_ENG],
                         ids=[case[0] for case in BAD_ENG])
def test_bad_vehicle_file_with_eng(write_vehicle, changes, key, words):
    path = write_vehicle(modified(BASE_ENG, changes), eng=True)
    with pytest.raises(InputError) as info:
        load_vehicle(path)
    path_tuple = tuple(key.split("."))
    line = line_of(path.read_text(encoding="utf-8"), path_tuple)
    assert_located(info.value, path, key, line, words)


def test_malformed_eng_names_the_eng_file_and_line(write_vehicle, tmp_path):
    path = write_vehicle(BASE_ENG, eng=True)
    eng = tmp_path / "motors" / "valkyrie.eng"
    lines = eng.read_text(encoding="utf-8").splitlines()
    header = next(i for i, text in enumerate(lines) if text and not text.startswith(";"))
    lines[header] = "1997-K650 54 488 21 0.93206"  # 5 fields, not 7
    eng.write_text("\n".join(lines) + "\n", encoding="utf-8")
    with pytest.raises(MotorFileError) as info:
        load_vehicle(path)
    message = str(info.value)
    assert message.startswith(f"{eng}:{header + 1}: "), message
    assert "header" in message


def test_empty_eng_file(write_vehicle, tmp_path):
    path = write_vehicle(BASE_ENG, eng=True)
    (tmp_path / "motors" / "valkyrie.eng").write_text("", encoding="utf-8")
    with pytest.raises(MotorFileError, match="empty motor file"):
        load_vehicle(path)


def test_drag_table_with_falling_mach_names_the_table_and_line(write_vehicle, tmp_path):
    (tmp_path / "cd.csv").write_text("mach, cd\n0.0, 0.45\n0.8, 0.50\n0.7, 0.60\n",
                                     encoding="utf-8")
    path = write_vehicle(modified(BASE, {("drag",): {"table": "cd.csv"}}))
    with pytest.raises(InputError) as info:
        load_vehicle(path)
    message = str(info.value)
    assert message.startswith(f"{tmp_path / 'cd.csv'}:4: "), message
    assert "does not rise" in message


@pytest.mark.parametrize("text, line, bad", [
    ("mach,cd\n0.1,abc\n0.5,0.5\n", 2, "'abc'"),    # the first data row: not a header
    ("0.1,abc\n0.5,0.5\n", 1, "'abc'"),               # no header at all
    ("mach,cd\nMach,CD\n0.1,0.5\n", 2, "'Mach'"),    # one header line only
    ("mach,cd\n0.1,0.5\n0.5,x0.6\n", 3, "'x0.6'"),
])
def test_drag_table_with_a_word_among_the_numbers_names_it_and_its_line(
        write_vehicle, tmp_path, text, line, bad):
    """A field that is not a number is an error naming it and its line (a first data row
    with one used to be skipped as a header, leaving 'fewer than two points')."""
    (tmp_path / "cd.csv").write_text(text, encoding="utf-8")
    path = write_vehicle(modified(BASE, {("drag",): {"table": "cd.csv"}}))
    with pytest.raises(InputError) as info:
        load_vehicle(path)
    message = str(info.value)
    assert message.startswith(f"{tmp_path / 'cd.csv'}:{line}: "), message
    assert f"{bad} is not a number" in message and "expected two numbers" in message


def test_drag_table_good(write_vehicle, tmp_path):
    (tmp_path / "cd.csv").write_text("mach, cd\n0.0, 0.45\n0.8, 0.50\n1.2, 0.60\n",
                                     encoding="utf-8")
    vehicle = load_vehicle(write_vehicle(modified(BASE, {("drag",): {"table": "cd.csv"}})))
    assert vehicle.drag.kind == "table"
    assert list(vehicle.drag.mach) == [0.0, 0.8, 1.2]
    assert float(vehicle.drag.cd_at(0.4)) == pytest.approx(0.475)


# ---------------------------------------------------------------------------
# bad files written as raw text: YAML-level problems
# ---------------------------------------------------------------------------
GOOD_TEXT = dump(BASE)


def _swap(old: str, new: str) -> str:
    assert GOOD_TEXT.count(old) == 1, old
    return GOOD_TEXT.replace(old, new)


def _line_containing(text: str, fragment: str, nth: int = 1) -> int:
    hits = [i + 1 for i, line in enumerate(text.splitlines()) if fragment in line]
    return hits[nth - 1]


# (id, file text, expected key path or None, expected line (int, or a fragment of the
# line, or None), words)
RAW = [
    ("syntax-unclosed-bracket", _swap("name: Kestrel HPR", "name: [Kestrel HPR"), None,
     None, ("is not valid yaml", "flow sequence (started on line 1)")),
    ("syntax-bad-indent", _swap("  dry_cg: 1.20 m", "     dry_cg: 1.20 m"), None,
     "dry_cg: 1.20 m", ("is not valid yaml",)),
    ("tab-indentation", _swap("  dry_cg: 1.20 m", "\tdry_cg: 1.20 m"), None,
     "dry_cg: 1.20 m", ("is not valid yaml", "\\t")),
    ("duplicate-key", _swap("  dry_cg: 1.20 m", "  dry_cg: 1.20 m\n  dry_cg: 1.30 m"),
     "mass.dry_cg", "dry_cg: 1.30 m", ("appears twice",)),
    ("duplicate-top-key", GOOD_TEXT + "name: Other\n", "name", "name: Other",
     ("appears twice",)),
    ("empty-file", "", None, None, ("is empty",)),
    ("only-comments", "# nothing here\n\n", None, None, ("is empty",)),
    ("top-level-list", "- name: Kestrel\n- body: []\n", None, None,
     ("must be a mapping", "got a list")),
    ("top-level-scalar", "Kestrel HPR\n", None, None, ("must be a mapping",)),
    ("two-documents", GOOD_TEXT + "---\nname: again\n", None, "---",
     ("is not valid yaml", "single document")),
    ("python-tag", _swap("name: Kestrel HPR", "name: !!python/object/apply:os.getcwd []"),
     None, "name: !!python", ("is not valid yaml", "constructor")),
    ("impossible-date", _swap("name: Kestrel HPR", "name: 2020-13-45"), None,
     "name: 2020-13-45", ("is not valid yaml", "2020-13-45")),
    ("integer-of-5000-digits", _swap("name: Kestrel HPR", "name: " + "9" * 5000), None,
     "name: 999", ("is not valid yaml", "cannot read the value")),
    ("nested-too-deeply", "body: " + "[" * 5000 + "]" * 5000 + "\n", None, None,
     ("nested too deeply",)),
    ("nested-51-levels", "body: " + "[" * 52 + "]" * 52 + "\n", None, 1,
     ("more than 50 levels",)),
    ("alias-under-unknown-key", "defaults: &d {length: 1 m}\n" + GOOD_TEXT, "defaults", 1,
     ("unknown key 'defaults'",)),
    ("non-string-key", _swap("  dry_cg: 1.20 m", "  dry_cg: 1.20 m\n  1.5: 3"), "mass",
     "mass:", ("key 1.5 that is not a name",)),
    ("null-key", _swap("  dry_cg: 1.20 m", "  dry_cg: 1.20 m\n  ~: 3"), "mass", "mass:",
     ("not a name",)),
]


@pytest.mark.parametrize("text, key, line, words", [case[1:] for case in RAW],
                         ids=[case[0] for case in RAW])
def test_bad_vehicle_text(write_vehicle, text, key, line, words):
    path = write_vehicle(text)
    with pytest.raises(InputError) as info:
        load_vehicle(path)
    if isinstance(line, str):
        line = _line_containing(text, line)
    if line is None and "is not valid yaml" in words:
        # a syntax error: some line must be given
        assert info.value.line is not None, str(info.value)
        line = info.value.line
    assert_located(info.value, path, key, line, words)


def test_syntax_error_line(write_vehicle):
    text = _swap("  dry_mass: 6.2 kg", "  dry_mass: [6.2 kg")
    path = write_vehicle(text)
    with pytest.raises(InputError) as info:
        load_vehicle(path)
    # the reader notices the unclosed bracket at or after the line that opened it
    opened = _line_containing(text, "dry_mass: [6.2")
    assert info.value.line is not None and info.value.line >= opened
    assert str(info.value).startswith(f"{path}:{info.value.line}: is not valid YAML")


def test_non_utf8(write_vehicle):
    path = write_vehicle(GOOD_TEXT.replace("Kestrel", "K\xe9strel").encode("latin-1"))
    with pytest.raises(InputError, match="is not UTF-8") as info:
        load_vehicle(path)
    assert str(info.value).startswith(f"{path}: ")


def test_file_over_the_size_limit(write_vehicle):
    path = write_vehicle(GOOD_TEXT + "#" * (MAX_FILE_BYTES + 1) + "\n")
    with pytest.raises(InputError, match="larger than the") as info:
        load_vehicle(path)
    assert str(info.value).startswith(f"{path}: ")


def test_missing_file(tmp_path):
    with pytest.raises(InputError, match="file not found"):
        load_vehicle(tmp_path / "nope.yaml")


def test_folder_instead_of_file(tmp_path):
    with pytest.raises(InputError, match="is not a file"):
        load_vehicle(tmp_path)


def _laughs(levels: int = 9, width: int = 9) -> str:
    """A flow-style "billion laughs" value: width**levels leaves through nested aliases."""
    def level(i: int) -> str:
        if i == 0:
            return "&l0 lol"
        return f"&l{i} [" + level(i - 1) + f", *l{i - 1}" * (width - 1) + "]"
    return level(levels)


LAUGH_SPOTS = [
    ("unknown-key", "revision: B", "revision: B\nlol: " + _laughs(), "lol"),
    ("body", None, None, "body[0]"),
    ("nose-shape", "shape: haack", "shape: " + _laughs(), "body[0].nose.shape"),
    ("tube-length", "length: 1.60 m", "length: " + _laughs(), "body[1].tube.length"),
    ("name", "name: Kestrel HPR", "name: " + _laughs(), "name"),
    ("fin-count", "count: 4", "count: " + _laughs(), "fins[0].count"),
    ("fin-profile", "profile: rounded", "profile: " + _laughs(), "fins[0].profile"),
]


@pytest.mark.parametrize("old, new, key", [spot[1:] for spot in LAUGH_SPOTS],
                         ids=[spot[0] for spot in LAUGH_SPOTS])
def test_billion_laughs_is_refused(write_vehicle, old, new, key):
    if old is None:  # the whole body
        data = modified(BASE, {("body",): "LAUGHS"})
        text = dump(data).replace("body: LAUGHS", "body: " + _laughs())
    else:
        text = _swap(old, new)
    path = write_vehicle(text)
    with pytest.raises(InputError) as info:
        load_vehicle(path)
    assert info.value.key == key
    assert str(info.value).startswith(f"{path}:")


# ---------------------------------------------------------------------------
# good files
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("path", sorted(VEHICLES.glob("*.yaml")), ids=lambda p: p.name)
def test_example_vehicles_load(path):
    from aerorep.io.stages_yaml import is_multistage, load_stack

    if is_multistage(path):  # a stages: file: every configuration is a Vehicle
        stack = load_stack(path)
        assert len(stack.configurations) >= 2
        assert all(isinstance(v, Vehicle) for v in stack.configurations)
        return
    vehicle = load_vehicle(path)
    assert isinstance(vehicle, Vehicle)
    assert vehicle.name
    assert vehicle.body.length > 0
    assert vehicle.source_text == path.read_text(encoding="utf-8")
    assert len(vehicle.source_sha256) == 64


def test_base_variants_load(write_vehicle):
    assert isinstance(load_vehicle(write_vehicle(BASE)), Vehicle)
    assert isinstance(load_vehicle(write_vehicle(BASE_ENG, name="eng.yaml", eng=True)), Vehicle)


def test_hpr_values_in_si():
    v = load_vehicle(VEHICLES / "hpr_k650.yaml")
    nose, tube, transition = v.body.parts
    assert nose.aft_radius == pytest.approx(0.049)  # 98 mm diameter
    assert nose.length == pytest.approx(0.40)
    assert tube.length == pytest.approx(1.60)
    assert transition.aft_radius == pytest.approx(0.040)  # 80 mm
    assert transition.fore_radius == pytest.approx(0.049)  # defaults to the part before
    assert v.body.length == pytest.approx(2.06)
    assert v.launch.elevation == pytest.approx(math.radians(85))
    assert v.launch.rail_length == pytest.approx(5.2)
    assert v.surface_roughness == pytest.approx(20e-6)
    assert v.dry.mass == pytest.approx(6.2)
    assert v.dry.pitch_inertia == pytest.approx(2.4)
    assert v.propulsion.thrust_misalignment == pytest.approx(math.radians(0.1))
    assert v.environment.wind.direction == pytest.approx(math.radians(270))
    assert v.requirements.rail_exit_speed_min == pytest.approx(20.0)
    fins = v.fins[0]
    assert (fins.count, fins.span, fins.thickness) == (4, pytest.approx(0.10),
                                                       pytest.approx(0.004))


def test_unit_strings_are_converted(write_vehicle):
    data = modified(BASE, {
        ("mass", "dry_pitch_inertia"): "4.2 kg m^2",
        ("mass", "dry_mass"): "6200 g",
        ("mass", "dry_roll_inertia"): "120 kg cm^2",
        (*TUBE, "length"): "63 in",
        ("motor", "thrust"): "0.65 kN",
        ("launch", "rail_length"): "17 ft",
        ("environment", "wind", "speed"): "10 knot",
        ("requirements", "max_dynamic_pressure"): "900 kPa",
        ("mass", "dry_cg"): 1.2,  # bare numbers are SI
    })
    data["body"][2]["transition"]["length"] = "60000 um"
    v = load_vehicle(write_vehicle(data))
    assert v.dry.pitch_inertia == pytest.approx(4.2)
    assert v.dry.roll_inertia == pytest.approx(0.012)
    assert v.dry.mass == pytest.approx(6.2)
    assert v.dry.cg == pytest.approx(1.2)
    assert v.body.parts[1].length == pytest.approx(63 * 0.0254)
    assert v.body.parts[2].length == pytest.approx(0.06)
    assert v.motor.average_thrust == pytest.approx(650.0, rel=1e-6)
    assert v.launch.rail_length == pytest.approx(17 * 0.3048)
    assert v.environment.wind.speed == pytest.approx(10 * 1852 / 3600)
    assert v.requirements.max_dynamic_pressure == pytest.approx(9e5)


def test_numbers_written_as_strings_are_si(write_vehicle):
    v = load_vehicle(write_vehicle(modified(BASE, {("mass", "dry_mass"): "6.2"})))
    assert v.dry.mass == pytest.approx(6.2)


def test_reference_diameter_defaults_to_largest_body_diameter(write_vehicle):
    assert "reference" not in HPR
    assert load_vehicle(write_vehicle(BASE)).reference_diameter == pytest.approx(0.098)
    # a flare to 120 mm: the flare's aft end is the largest diameter
    flared = modified(BASE, {(*TRANS, "aft_diameter"): "120 mm"})
    assert load_vehicle(write_vehicle(flared)).reference_diameter == pytest.approx(0.120)
    given_ref = modified(BASE, {("reference",): {"diameter": "80 mm"}})
    assert load_vehicle(write_vehicle(given_ref)).reference_diameter == pytest.approx(0.080)


def test_sweep_angle_45_deg_gives_sweep_equal_to_span(write_vehicle):
    data = modified(BASE, {F + ("sweep",): DELETE, F + ("sweep_angle",): "45 deg"})
    fins = load_vehicle(write_vehicle(data)).fins[0]
    assert fins.sweep == pytest.approx(fins.span)


def test_propellant_mass_from_eng_header(write_vehicle):
    v = load_vehicle(write_vehicle(BASE_ENG, eng=True))
    assert v.motor.propellant_mass == pytest.approx(ENG_PROPELLANT)
    assert v.motor.total_mass == pytest.approx(ENG_TOTAL)
    # grain size from the header too: 54 mm x 488 mm
    assert v.propulsion.grain_diameter == pytest.approx(0.054)
    assert v.propulsion.grain_length == pytest.approx(0.488)


def test_propellant_mass_override(write_vehicle):
    data = modified(BASE_ENG, {("motor", "propellant_mass"): "850 g"})
    v = load_vehicle(write_vehicle(data, eng=True))
    assert v.motor.propellant_mass == pytest.approx(0.85)


def test_propellant_mass_override_larger_than_motor(write_vehicle):
    data = modified(BASE_ENG, {("motor", "propellant_mass"): f"{ENG_TOTAL + 0.1} kg"})
    path = write_vehicle(data, eng=True)
    with pytest.raises(InputError) as info:
        load_vehicle(path)
    line = line_of(path.read_text(encoding="utf-8"), ("motor", "propellant_mass"))
    assert_located(info.value, path, "motor.propellant_mass", line,
                   ("exceeds total motor mass",))


def test_aliases_in_a_good_file(write_vehicle):
    text = _swap("  diameter: 98 mm\n- tube:", "  diameter: &d 98 mm\n- tube:")
    text = text.replace("    diameter: 98 mm", "    diameter: *d", 1)
    assert "*d" in text
    v = load_vehicle(write_vehicle(text))
    assert v.body.parts[1].fore_radius == pytest.approx(0.049)


def test_error_under_an_alias_is_reported_at_the_alias(write_vehicle):
    text = _swap("- nose:\n", "- &n\n  nose:\n")
    text = text.replace("- transition:", "- *n\n- transition:", 1)
    path = write_vehicle(text)
    with pytest.raises(InputError) as info:
        load_vehicle(path)
    assert_located(info.value, path, "body[2].nose", _line_containing(text, "- *n"),
                   ("a nose must be the first body part",))


def test_recursive_alias(write_vehicle):
    path = write_vehicle(_swap("name: Kestrel HPR", "name: &a [*a]"))
    with pytest.raises(InputError) as info:
        load_vehicle(path)
    assert_located(info.value, path, "name", 1, ("must be a text", "got a list"))


def test_byte_order_mark_is_accepted(write_vehicle):
    path = write_vehicle(b"\xef\xbb\xbf" + GOOD_TEXT.encode("utf-8"))
    assert load_vehicle(path).name == "Kestrel HPR"


def test_haack_default_parameter(write_vehicle):
    v = load_vehicle(write_vehicle(modified(BASE, {NOSE + ("parameter",): DELETE})))
    assert v.body.parts[0].parameter == 0.0


def test_optional_sections_may_be_null(write_vehicle):
    data = modified(BASE, {("environment",): None, ("requirements",): None, ("fins",): None})
    v = load_vehicle(write_vehicle(data))
    assert v.fins == ()
    assert v.environment.wind.speed == 0.0
    assert v.requirements.static_margin_min is None


# ---------------------------------------------------------------------------
# any junk at any place: a Vehicle or an InputError, nothing else
# ---------------------------------------------------------------------------
def _paths(node, prefix=()):
    """Every key path of a nested dict/list, leaves and inner nodes."""
    out = [prefix] if prefix else []
    if isinstance(node, dict):
        for key, value in node.items():
            out += _paths(value, prefix + (key,))
    elif isinstance(node, list):
        for index, value in enumerate(node):
            out += _paths(value, prefix + (index,))
    return out


def _leaves(node, prefix=()):
    if isinstance(node, dict):
        return [p for k, v in node.items() for p in _leaves(v, prefix + (k,))]
    if isinstance(node, list):
        return [p for i, v in enumerate(node) for p in _leaves(v, prefix + (i,))]
    return [prefix]


UNITS = ["m", "mm", "in", "kg", "g", "s", "N", "lbf", "deg", "rad", "kg m^2", "kPa",
         "m/s", "knot", "", "furlong", "m**2", "1/s"]
scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(min_value=-10**6, max_value=10**6),
    st.integers(min_value=-10**400, max_value=10**400),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0, -1, 1e308, -1e-300, 2.5, 10000, float("nan"), float("inf")]),
    st.text(max_size=30),
    st.builds(lambda x, u: f"{x:g} {u}".strip(), st.floats(allow_nan=True, allow_infinity=True),
              st.sampled_from(UNITS)),
    st.sampled_from(["haack", "conical", "secant_ogive", "flat", "us1976", "motors/valkyrie.eng",
                     "1e999 m", "-0 m", "9**9**9 m", "nan deg", "85"]),
)
junk = st.recursive(scalars, lambda inner: st.one_of(
    st.lists(inner, max_size=4),
    st.dictionaries(st.text(max_size=12), inner, max_size=4)), max_leaves=8)
BASE_LEAVES = {"base": _leaves(BASE), "eng": _leaves(BASE_ENG)}
BASE_PATHS = {"base": _paths(BASE), "eng": _paths(BASE_ENG)}


@st.composite
def mutations(draw):
    which = draw(st.sampled_from(["base", "eng"]))
    base = BASE if which == "base" else BASE_ENG
    data = copy.deepcopy(base)
    for _ in range(draw(st.integers(min_value=1, max_value=3))):
        pool = BASE_LEAVES[which] if draw(st.booleans()) else BASE_PATHS[which]
        path = draw(st.sampled_from(pool))
        node = data
        try:
            for part in path[:-1]:
                node = node[part]
            if draw(st.integers(0, 9)) == 0 and isinstance(node, dict):
                node.pop(path[-1], None)
            else:
                node[path[-1]] = draw(junk)
        except (KeyError, IndexError, TypeError):
            pass  # an earlier mutation removed or replaced this path
    return which, data


@settings(max_examples=200, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(mutations())
def test_mutated_vehicle_loads_or_raises_input_error(tmp_path_factory, case):
    which, data = case
    folder = tmp_path_factory.mktemp("mutant")
    if which == "eng":
        (folder / "motors").mkdir()
        shutil.copy(ENG, folder / "motors" / "valkyrie.eng")
    path = folder / "vehicle.yaml"
    path.write_text(dump(data), encoding="utf-8")
    try:
        result = load_vehicle(path)
    except InputError as exc:
        message = str(exc)
        assert message.startswith(str(path)) or message.startswith(str(folder))
        assert len(message) < 2000
    else:
        assert isinstance(result, Vehicle)


def test_motor_found_in_a_folder_by_designation(tmp_path):
    """motor.motor_folder with a designation: the RASP name, or the common name in it."""
    import shutil

    (tmp_path / "m").mkdir()
    for eng in (VEHICLES / "motors").glob("*.eng"):
        shutil.copy(eng, tmp_path / "m" / eng.name)
    text = (VEHICLES / "hpr_k650.yaml").read_text()
    good = text.replace("  thrust_curve: motors/valkyrie.eng", "  motor_folder: m\n  designation: K650\n  #")
    path = tmp_path / "v.yaml"
    path.write_text(good)
    vehicle = load_vehicle(path)
    assert vehicle.motor.designation == "1997-K650-PK-21"
    path.write_text(good.replace("designation: K650", "designation: Z9"))
    with pytest.raises(InputError, match=r"motor\.designation: no motor 'Z9'"):
        load_vehicle(path)
