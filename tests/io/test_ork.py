"""Tests of the OpenRocket .ork importer.

OpenRocket's own example designs (../shared/reference/openrocket-examples/)
must import, give a vehicle file that loads, match the XML geometry and
OpenRocket's stored mass and cg; hand-made files (tests/data/ork/) check the
shapes, positions and overrides; hostile files are built here.
"""

import gzip
import math
import re
import zipfile
from pathlib import Path
from xml.etree import ElementTree as ET

import numpy as np
import pandas as pd
import pytest

from aerorep.errors import InputError
from aerorep.io import ork
from aerorep.io.ork import import_ork
from aerorep.io.vehicle_yaml import load_vehicle
from aerorep.vehicle.geometry import nose_radius

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
SHAPES = DATA / "ork" / "shapes.ork"
MOTORS = DATA / "motors"
EXAMPLES = DATA / "openrocket-examples"  # OpenRocket's examples, copied (SOURCE.md)
EXAMPLE_FILES = sorted(EXAMPLES.glob("*.ork"))
STORED_CSV = EXAMPLES / "openrocket_stored_values.csv"
needs_examples = pytest.mark.skipif(not EXAMPLE_FILES, reason="OpenRocket examples not present")

#: Stages of each example (from the files' <stage> elements).
STAGES = {"A simple model rocket.ork": 1, "Airstart timing.ork": 1,
          "Base drag hack (short-wide).ork": 1, "Clustered motors.ork": 1,
          "Three stage low power rocket.ork": 3, "Tube fin rocket.ork": 1,
          "Two stage high power rocket.ork": 2, "rasaero-01.One-stage.ork": 1,
          "rasaero-02.Two-stage.ork": 2, "rasaero-03.Three-stage.ork": 3,
          "simplerocket.ork": 1}

# Mass tolerance: OpenRocket writes its stored mass with 3 to 4 significant digits
# (0.048 kg: +-0.0005 kg, 1 %), and the importer's fillet and rail-button volumes are
# approximations of OpenRocket's: allow 2.5 % or 0.6 g, whichever is larger.
MASS_RTOL, MASS_ATOL = 0.025, 0.0006
# cg tolerance: the stored cg (4 digits) minus the motor taken at its middle; allow
# 1 % of the body length (a tenth of the 10 %-of-length margin a design review reads).
CG_FRACTION = 0.01


def _load_with_motor(imp, tmp_path, eng=MOTORS / "lince.eng"):
    """Write the vehicle file, pointing its motor at a real .eng when none was found: one
    whose header gives no case mass (loaded = propellant), since the importer, finding no
    motor file, left the case out of the dry mass, which the loader checks it holds."""
    text = imp.yaml_text
    if imp.motor is None or imp.motor.eng_file is None:
        text = re.sub(r"thrust_curve: \S+", f"thrust_curve: {eng.as_posix()}", text)
    path = tmp_path / "vehicle.yaml"
    path.write_text(text)
    return load_vehicle(path)


#: The vehicle file writes lengths with 9 significant digits.
WRITTEN = 1e-8


def _xml(path: Path) -> ET.Element:
    return ET.fromstring(ork.read_ork_xml(path))


# ---------------------------------------------------------------------------
# OpenRocket's examples
# ---------------------------------------------------------------------------
@needs_examples
@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=lambda p: p.name)
def test_example_imports_and_loads(path, tmp_path):
    imp = import_ork(path, motor_dirs=[MOTORS])
    assert len(imp.stages) == STAGES[path.name]
    vehicle = _load_with_motor(imp, tmp_path)
    assert vehicle.dry.mass == pytest.approx(imp.dry.mass, rel=1e-5)
    # every other stage is named in a warning; no motor file was found for these
    # small motors, and the warning says where to put it
    for stage in imp.stages[1:]:
        assert any(stage.name in w and "not in this vehicle file" in w for w in imp.warnings)
    assert any("no .eng file found" in w and "put the thrust curve there" in w
               for w in imp.warnings)
    # the vehicle file repeats every warning in its header
    for w in imp.warnings:
        assert f"#  - {w}" in imp.yaml_text


@needs_examples
@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=lambda p: p.name)
def test_example_geometry_matches_the_xml(path, tmp_path):
    imp = import_ork(path)
    vehicle = _load_with_motor(imp, tmp_path)
    root = _xml(path)
    stage = root.find("rocket/subcomponents/stage")
    body = [c for c in stage.find("subcomponents") if c.tag in ("nosecone", "bodytube",
                                                               "transition")]
    nose = body[0]
    assert vehicle.body.parts[0].length == pytest.approx(float(nose.findtext("length")),
                                                         rel=WRITTEN)
    xml_length = sum(float(c.findtext("length")) for c in body)
    dropped = [w for w in imp.warnings if "left out of the body" in w]
    extended = [w for w in imp.warnings if "the body is extended" in w]
    if not dropped and not extended:
        assert vehicle.body.length == pytest.approx(xml_length, rel=WRITTEN)
    # trapezoidal fins exactly as in the file, in file order among the top stage's fins
    xml_traps = [f for f in stage.iter("trapezoidfinset")]
    vehicle_fins = list(vehicle.fins)
    for fins in xml_traps:
        match = [f for f in vehicle_fins
                 if f.root_chord == pytest.approx(float(fins.findtext("rootchord")), rel=WRITTEN)
                 and f.span == pytest.approx(float(fins.findtext("height")), rel=WRITTEN)]
        assert match, f"no fin set of root chord {fins.findtext('rootchord')}"
        f = match[0]
        assert f.tip_chord == pytest.approx(float(fins.findtext("tipchord")), rel=WRITTEN)
        assert f.sweep == pytest.approx(float(fins.findtext("sweeplength")), rel=WRITTEN)
        assert f.count == int(fins.findtext("fincount"))
        assert f.thickness == pytest.approx(float(fins.findtext("thickness")), rel=WRITTEN)


def _stored_rows():
    if not STORED_CSV.exists():
        return []
    frame = pd.read_csv(STORED_CSV)
    return [row for _, row in frame.iterrows()]


@needs_examples
@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=lambda p: p.name)
def test_mass_and_cg_against_openrocket(path):
    imp = import_ork(path)
    if path.name == "simplerocket.ork":  # OpenRocket 1.1: the file stores no simulation
        assert not any(sim.branches for sim in imp.simulations) and not imp.mass_checks
        return
    assert imp.mass_checks
    for check in imp.mass_checks:
        assert check.computed_mass == pytest.approx(
            check.stored_mass, rel=MASS_RTOL, abs=MASS_ATOL), check.simulation
        if check.stored_cg is not None:
            length = sum(s.length for s in imp.stages)
            assert abs(check.computed_cg - check.stored_cg) <= CG_FRACTION * length, \
                check.simulation


@needs_examples
def test_every_single_motor_design_has_a_cg_check():
    # the designs with one motor per configuration give a stored structure cg
    for name in ("A simple model rocket.ork", "Base drag hack (short-wide).ork",
                 "Tube fin rocket.ork", "rasaero-01.One-stage.ork"):
        imp = import_ork(EXAMPLES / name)
        assert all(c.stored_cg is not None for c in imp.mass_checks), name


@needs_examples
@pytest.mark.parametrize("row", _stored_rows(),
                         ids=lambda r: f"{r['file']}|{r['sim']}|{r['point']}")
def test_stored_series_match_openrocket_csv(row):
    imp = _cached_import(row["file"])
    frame = imp.stored[row["sim"]]
    for column in ("time", "altitude", "mach", "x_cp", "x_cg", "stability_cal", "cd",
                   "cd_friction", "cd_pressure", "cd_base"):
        assert column in frame.columns
    i = int(np.argmin(np.abs(frame["time"].to_numpy() - row["Time"])))
    got = frame.iloc[i]
    assert got["time"] == pytest.approx(row["Time"], abs=1e-3)
    # the CSV rounds to 3 or 4 significant digits
    for csv_name, column in (("Altitude", "altitude"), ("CP location", "x_cp"),
                             ("CG location", "x_cg"), ("Drag coefficient", "cd"),
                             ("Mass", "mass")):
        if math.isfinite(row[csv_name]) and math.isfinite(got[column]):
            assert got[column] == pytest.approx(row[csv_name], rel=2e-3, abs=1e-3), csv_name


_IMPORTS: dict = {}


def _cached_import(name):
    if name not in _IMPORTS:
        _IMPORTS[name] = import_ork(EXAMPLES / name)
    return _IMPORTS[name]


@needs_examples
def test_examples_warn_for_what_aerorep_cannot_represent():
    cases = {
        "Clustered motors.ork": ("elliptical fins written as an equivalent trapezoid",
                                 "a cluster of 4"),
        "Tube fin rocket.ork": ("tube fins are not modelled",),
        "Base drag hack (short-wide).ork": ("base-drag hack", "freeform fins written"),
        "Airstart timing.ork": ("I211W", "aerorep flies one motor per stage"),
        "Two stage high power rocket.ork": ("railbutton 'Rail Button': counted as mass",),
        "rasaero-02.Two-stage.ork": ("mass overridden to 1.531 kg for the whole stage",),
    }
    for name, phrases in cases.items():
        warnings = " | ".join(import_ork(EXAMPLES / name).warnings)
        for phrase in phrases:
            assert phrase in warnings, (name, phrase)


@needs_examples
def test_multistage_components_per_stage():
    imp = import_ork(EXAMPLES / "Two stage high power rocket.ork")
    sustainer, booster = imp.stages
    assert sustainer.name == "Sustainer" and booster.name == "Booster"
    assert booster.x_fore == pytest.approx(sustainer.length, rel=1e-12)
    assert {c.stage for c in sustainer.components} == {0}
    assert any(c.name == "Booster motor mount" for c in booster.components)
    assert {m.stage for m in imp.motors} == {0, 1}
    assert imp.motor.stage == 0 and imp.motor.designation == "H148R"


# ---------------------------------------------------------------------------
# hand-made design: shapes, positions, overrides, motor
# ---------------------------------------------------------------------------
@pytest.fixture(scope="module")
def shapes():
    return import_ork(SHAPES, motor_dirs=[MOTORS])


def _component(imp, name):
    (comp,) = [c for c in imp.stages[0].components if c.name == name]
    return comp


def test_shapes_vehicle_loads_with_the_found_motor(shapes, tmp_path):
    assert shapes.config_id == "cfg-b"  # the default configuration, not the first
    assert shapes.motor.designation == "K828FJ"
    assert shapes.motor.eng_file == MOTORS / "AeroTech_K828FJ.eng"
    path = tmp_path / "v.yaml"
    path.write_text(shapes.yaml_text)
    vehicle = load_vehicle(path)
    assert vehicle.propulsion.motor.designation == "K828FJ"
    # motor: mount aft end 0.3+0.5+0.1+0.8 = 1.7 m, 0.02 m overhang, 0.3 m long
    assert vehicle.propulsion.nozzle_exit == pytest.approx(1.72, rel=1e-12)
    assert vehicle.propulsion.propellant_cg == pytest.approx(1.57, rel=1e-12)
    # dry mass: components plus the K828FJ case (2.255 - 1.45 kg)
    parts = sum(c.mass.mass for c in shapes.stages[0].components)
    assert vehicle.dry.mass == pytest.approx(parts + 0.805, rel=1e-5)


def test_shapes_body(shapes, tmp_path):
    path = tmp_path / "v.yaml"
    path.write_text(shapes.yaml_text)
    parts = load_vehicle(path).body.parts
    assert [type(p).__name__ for p in parts] == ["Nose", "Tube", "Transition", "Tube",
                                                 "Transition"]
    nose, _, ogive, aft, boattail = parts
    assert (nose.shape, nose.parameter) == ("haack", pytest.approx(0.3333))
    assert nose.aft_radius == pytest.approx(0.05)  # auto: the next tube's radius
    assert ogive.shape == "secant_ogive" and ogive.aft_radius == pytest.approx(0.06)
    assert aft.aft_radius == pytest.approx(0.06)   # auto radius from the transition
    assert (boattail.shape, boattail.parameter) == ("power", 0.5)
    assert boattail.aft_radius == pytest.approx(0.045)


def _openrocket_ogive(x, length, radius, k):
    """OpenRocket's ogive of parameter k: an arc through the tip and base, centre at x = L/k."""
    rho = math.sqrt((length ** 2 + radius ** 2) * (((2 - k) * length) ** 2 + (k * radius) ** 2)
                    / (4 * (k * radius) ** 2))
    xc = length / k
    y0 = math.sqrt(rho ** 2 - xc ** 2)
    return np.sqrt(rho ** 2 - (xc - x) ** 2) - y0


@pytest.mark.parametrize("k", [0.2, 0.5, 0.8, 0.999])
@pytest.mark.parametrize("length, radius", [(0.3, 0.05), (0.1, 0.0125), (0.5, 0.2)])
def test_openrocket_ogive_maps_to_the_same_profile(k, length, radius):
    node = ork._Node(ET.fromstring(f"<nosecone><shape>ogive</shape><shapeparameter>{k}"
                                   "</shapeparameter></nosecone>"), "nosecone", "t.ork")
    shape, p = ork._shape(node, ork._State(file="t.ork", config=None), "nose", length, radius)
    x = np.linspace(0, length, 41)
    np.testing.assert_allclose(nose_radius(shape, x, length, radius, p),
                               _openrocket_ogive(x, length, radius, k), atol=1e-9 * radius)


def test_shapes_positions_and_overrides(shapes):
    bulkhead = _component(shapes, "Bulkhead")        # bottom of the 0.3..0.8 m tube
    assert bulkhead.x == pytest.approx(0.8 - 0.006)
    assert bulkhead.mass.mass == pytest.approx(0.2)  # <overridemass>
    assert bulkhead.mass_note == "override"
    payload = _component(shapes, "Payload")          # middle of the tube
    assert payload.mass.cg == pytest.approx(0.55)
    ballast = _component(shapes, "Ballast")          # absolute 0.35 m, cg at its top
    assert ballast.x == pytest.approx(0.35) and ballast.mass.cg == pytest.approx(0.35)
    fins = _component(shapes, "Main fins")           # bottom -0.01 of the 0.9..1.7 m tube
    assert fins.x == pytest.approx(1.7 - 0.2 - 0.01)
    # fins: 4 x area 0.014 m^2 x 4 mm x 1800 kg/m^3
    assert fins.mass.mass == pytest.approx(4 * 0.014 * 0.004 * 1800, rel=1e-12)
    tube = _component(shapes, "Forward tube")        # thin-walled tube, exact
    assert tube.mass.mass == pytest.approx(1200 * math.pi * (0.05 ** 2 - 0.049 ** 2) * 0.5)
    ring = _component(shapes, "Ring")                # auto radii: tube bore and mount tube
    assert ring.mass.mass == pytest.approx(700 * math.pi * (0.0585 ** 2 - 0.0195 ** 2) * 0.005)


def test_shapes_equivalent_trapezoids(shapes, tmp_path):
    path = tmp_path / "v.yaml"
    path.write_text(shapes.yaml_text)
    fins = load_vehicle(path).fins
    canards = fins[0]  # elliptical: same root, span and area (pi/4 c h)
    assert canards.root_chord == pytest.approx(0.06) and canards.span == pytest.approx(0.04)
    assert 0.5 * (canards.root_chord + canards.tip_chord) * canards.span == pytest.approx(
        math.pi / 4 * 0.06 * 0.04, rel=1e-4)
    strakes = fins[2]  # freeform (0,0) (0.05,0.02) (0.2,0.02) (0.25,0): a trapezoid itself
    assert (strakes.root_chord, strakes.tip_chord, strakes.span, strakes.sweep) == (
        pytest.approx(0.25), pytest.approx(0.15), pytest.approx(0.02), pytest.approx(0.05))
    assert any("elliptical fins written as an equivalent trapezoid" in w
               for w in shapes.warnings)


def test_shapes_unknown_component_is_a_warning(shapes):
    assert any("spaceship 'Not a real component'" in w and "unknown component" in w
               for w in shapes.warnings)


def test_motor_not_found_gives_a_placeholder_and_a_clear_error(tmp_path):
    imp = import_ork(SHAPES)  # no motor folders
    assert imp.motor.eng_file is None
    assert "# MOTOR FILE NEEDED: AeroTech K828FJ" in imp.yaml_text
    assert "thrust_curve: motors/AeroTech_K828FJ.eng" in imp.yaml_text
    path = tmp_path / "v.yaml"
    path.write_text(imp.yaml_text)
    with pytest.raises(InputError, match=r"thrust_curve: file 'motors/AeroTech_K828FJ.eng' not "
                                         "found"):
        load_vehicle(path)


def test_relative_motor_path(tmp_path):
    imp = import_ork(SHAPES, motor_dirs=[MOTORS], yaml_dir=tmp_path)
    line = next(l for l in imp.yaml_text.splitlines() if "thrust_curve" in l)
    assert not Path(line.split(":", 1)[1].strip()).is_absolute()
    (tmp_path / "v.yaml").write_text(imp.yaml_text)
    assert load_vehicle(tmp_path / "v.yaml").propulsion.motor.designation == "K828FJ"


def test_zipped_and_gzipped_give_the_same(tmp_path, shapes):
    data = SHAPES.read_bytes()
    zipped = tmp_path / "z.ork"
    with zipfile.ZipFile(zipped, "w", zipfile.ZIP_DEFLATED) as archive:
        archive.writestr("rocket.ork", data)
        archive.writestr("decals/a.png", b"png")
    gz = tmp_path / "g.ork"
    gz.write_bytes(gzip.compress(data))
    for path in (zipped, gz):
        imp = import_ork(path, motor_dirs=[MOTORS])
        assert imp.dry == shapes.dry
        assert imp.yaml_text.replace(path.name, "shapes.ork") == shapes.yaml_text


@pytest.mark.parametrize("version, ok", [("1.0", True), ("1.4", True), ("1.10", True),
                                         ("2.0", False), ("abc", False)])
def test_format_versions(tmp_path, version, ok):
    text = SHAPES.read_text().replace('version="1.9"', f'version="{version}"')
    path = tmp_path / "v.ork"
    path.write_text(text)
    if ok:
        import_ork(path)
    else:
        with pytest.raises(InputError, match="version"):
            import_ork(path)


def test_newer_minor_version_warns(tmp_path):
    path = tmp_path / "v.ork"
    path.write_text(SHAPES.read_text().replace('version="1.9"', 'version="1.11"'))
    assert any("newer than the newest known" in w for w in import_ork(path).warnings)


# ---------------------------------------------------------------------------
# bad and hostile files
# ---------------------------------------------------------------------------
def test_not_zip_nor_xml(tmp_path):
    path = tmp_path / "junk.ork"
    path.write_bytes(b"\x00\x01binary junk, not a design")
    with pytest.raises(InputError, match=r"junk\.ork: not an OpenRocket file"):
        import_ork(path)


def test_wrong_xml(tmp_path):
    path = tmp_path / "other.ork"
    path.write_text("<html><body/></html>")
    with pytest.raises(InputError, match="root is <html>, not <openrocket>"):
        import_ork(path)


def test_broken_xml_names_the_line(tmp_path):
    path = tmp_path / "broken.ork"
    path.write_text(SHAPES.read_text().replace("</nosecone>", "</nosecon>"))
    with pytest.raises(InputError, match=r"broken\.ork:\d+: not well-formed XML"):
        import_ork(path)


def test_zip_without_ork_xml(tmp_path):
    path = tmp_path / "nothing.ork"
    with zipfile.ZipFile(path, "w") as archive:
        archive.writestr("readme.txt", "hello")
    with pytest.raises(InputError, match="zip archive holds no OpenRocket XML.*readme.txt"):
        import_ork(path)


def test_truncated_zip(tmp_path):
    whole = tmp_path / "whole.ork"
    with zipfile.ZipFile(whole, "w", zipfile.ZIP_DEFLATED) as archive:
        archive.writestr("rocket.ork", SHAPES.read_bytes())
    cut = tmp_path / "cut.ork"
    cut.write_bytes(whole.read_bytes()[:300])
    with pytest.raises(InputError, match="cut.ork: corrupt or truncated zip"):
        import_ork(cut)


def test_entity_expansion_bomb_refused(tmp_path):
    bomb = ('<?xml version="1.0"?>\n<!DOCTYPE openrocket [\n <!ENTITY a "aaaaaaaaaa">\n'
            ' <!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">\n'
            ' <!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;">\n]>\n'
            '<openrocket version="1.9"><rocket><name>&c;</name></rocket></openrocket>')
    path = tmp_path / "bomb.ork"
    path.write_text(bomb)
    with pytest.raises(InputError, match="bomb.ork: XML refused: it declares entities"):
        import_ork(path)


def test_external_entity_refused(tmp_path):
    text = ('<?xml version="1.0"?><!DOCTYPE openrocket [<!ENTITY x SYSTEM '
            '"file:///etc/passwd">]><openrocket version="1.9"><rocket><name>&x;</name>'
            '</rocket></openrocket>')
    path = tmp_path / "xxe.ork"
    path.write_text(text)
    with pytest.raises(InputError, match="XML refused"):
        import_ork(path)


def test_zip_bomb_is_stopped_by_the_bounded_read(tmp_path, monkeypatch):
    # a member that inflates past the limit; the limit is lowered so that the test
    # file stays small (the real limit is ork.MAX_XML_BYTES)
    monkeypatch.setattr(ork, "MAX_XML_BYTES", 1_000_000)
    path = tmp_path / "bomb.ork"
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as archive:
        archive.writestr("rocket.ork", b"<" + b" " * 5_000_000 + b"/>")
    assert path.stat().st_size < 50_000
    with pytest.raises(InputError, match="expands to more than 1000000 bytes"):
        import_ork(path)


def test_gzip_bomb_is_stopped(tmp_path, monkeypatch):
    monkeypatch.setattr(ork, "MAX_XML_BYTES", 1_000_000)
    path = tmp_path / "bomb.ork"
    path.write_bytes(gzip.compress(b" " * 5_000_000))
    with pytest.raises(InputError, match="expands to more than"):
        import_ork(path)


def test_too_many_zip_members(tmp_path, monkeypatch):
    monkeypatch.setattr(ork, "MAX_ZIP_MEMBERS", 10)
    path = tmp_path / "many.ork"
    with zipfile.ZipFile(path, "w") as archive:
        for i in range(11):
            archive.writestr(f"f{i}.png", b"x")
    with pytest.raises(InputError, match="zip archive has 11 members"):
        import_ork(path)


def test_missing_required_element_names_its_xml_path(tmp_path):
    text = SHAPES.read_text().replace("<length>0.3</length>", "", 1)
    path = tmp_path / "nolength.ork"
    path.write_text(text)
    with pytest.raises(InputError,
                       match=r"rocket/stage\[1\]/nosecone\[1\]/length: missing <length>"):
        import_ork(path)


def test_bad_number_names_its_xml_path(tmp_path):
    text = SHAPES.read_text().replace("<rootchord>0.2</rootchord>",
                                      "<rootchord>wide</rootchord>")
    path = tmp_path / "bad.ork"
    path.write_text(text)
    with pytest.raises(InputError, match=r"bodytube\[2\]/trapezoidfinset\[1\]/rootchord: "
                                         r"<rootchord> is 'wide', not a number"):
        import_ork(path)


def test_missing_material_density(tmp_path):
    text = SHAPES.read_text().replace('density="1800.0">Fibreglass', '>Fibreglass', 1)
    path = tmp_path / "nodensity.ork"
    path.write_text(text)
    with pytest.raises(InputError, match="trapezoidfinset\\[1\\]/material: <material> has no "
                                         "density"):
        import_ork(path)


def test_missing_file(tmp_path):
    with pytest.raises(InputError, match="OpenRocket file not found"):
        import_ork(tmp_path / "none.ork")


# ---------------------------------------------------------------------------
# multi-stage designs: the ``stages:`` vehicle file
# ---------------------------------------------------------------------------
@needs_examples
@pytest.mark.parametrize("name", ["Two stage high power rocket.ork",
                                  "Three stage low power rocket.ork",
                                  "rasaero-02.Two-stage.ork", "rasaero-03.Three-stage.ork"])
def test_multistage_examples_import_to_a_stages_file_that_loads(name, tmp_path):
    from aerorep.io.stages_yaml import is_multistage, load_stack

    imp = import_ork(EXAMPLES / name, motor_dirs=[MOTORS])
    assert imp.stages_yaml_text is not None
    text = re.sub(r"thrust_curve: \S+", f"thrust_curve: {(MOTORS / 'lince.eng').as_posix()}",
                  imp.stages_yaml_text)
    path = tmp_path / "stack.yaml"
    path.write_text(text)
    assert is_multistage(path)
    stack = load_stack(path)
    assert len(stack.stages) == len(imp.stages) == STAGES[name]
    for st, ork_stage in zip(stack.stages, imp.stages):
        # a name OpenRocket gives two stages (the three-stage example's two boosters) is
        # made unique for the stages file
        assert st.name in (ork_stage.name, f"{ork_stage.name} (stage {st.index + 1})")
        assert st.x_fore == pytest.approx(ork_stage.x_fore, abs=1e-6)
        # each lower stage's dry mass is its structure (no motor case: no .eng found)
        if st.index > 0:
            assert st.dry.mass == pytest.approx(ork_stage.mass.mass, rel=1e-5)
    assert stack.configurations[0].length == pytest.approx(
        sum(s.length for s in imp.stages), abs=1e-6)
    assert stack.configurations[-1].dry.mass == pytest.approx(imp.dry.mass, rel=1e-5)
    assert len({st.name for st in stack.stages}) == len(stack.stages)
    # every warning of the stages file is in its header
    for w in imp.stages_warnings:
        assert f"#  - {w}" in imp.stages_yaml_text
    assert "not in this vehicle file" not in imp.stages_yaml_text


@needs_examples
def test_multistage_events_from_openrocket():
    import yaml

    data = yaml.safe_load(import_ork(EXAMPLES / "rasaero-02.Two-stage.ork").stages_yaml_text)
    dart, booster = data["stages"]
    # the dart ignites at the booster's burnout, the booster separates at its burnout
    assert dart["ignition"] == {"after_burnout_of_stage_below": "0 s"}
    assert booster["separation"] == {"after_burnout": "0 s"}
    assert booster["ignition"] == {"at": "liftoff"}
    warnings = " | ".join(import_ork(EXAMPLES / "rasaero-03.Three-stage.ork").stages_warnings)
    assert "ignition event 'launch' cannot be written" in warnings


def test_single_stage_design_has_no_stages_file(shapes):
    assert shapes.stages_yaml_text is None and shapes.stages_warnings == ()


def test_an_empty_fin_set_is_left_out_with_a_warning(tmp_path, shapes):
    # OpenRocket saves a fin set of 0 fins; a vehicle file's count is 1 to 64, so the
    # importer leaves it out rather than write a file `check` refuses
    data = ork.read_ork_xml(SHAPES).replace(b"<fincount>4</fincount>",
                                            b"<fincount>0</fincount>", 1)
    path = tmp_path / "empty-fins.ork"
    path.write_bytes(gzip.compress(data))
    imp = import_ork(path, motor_dirs=[MOTORS])
    assert any("a fin set of 0 fins, left out" in w for w in imp.warnings)
    (tmp_path / "v.yaml").write_text(imp.yaml_text)
    (tmp_path / "s.yaml").write_text(shapes.yaml_text)
    fewer = load_vehicle(tmp_path / "v.yaml").fins
    assert len(fewer) == len(load_vehicle(tmp_path / "s.yaml").fins) - 1
    assert all(f.count >= 1 for f in fewer)


def test_a_delay_that_is_not_a_number_is_warned_of_not_silently_zero(tmp_path):
    """Fuzzing: a NaN or negative stage ignition delay became 0 s without a word."""
    with zipfile.ZipFile(EXAMPLES / "Two stage high power rocket.ork") as source:
        xml = source.read("rocket.ork").decode("utf-8")
    assert "<ignitiondelay>0.0</ignitiondelay>" in xml
    design = tmp_path / "nan-delay.ork"
    with zipfile.ZipFile(design, "w") as target:
        target.writestr("rocket.ork", xml.replace("<ignitiondelay>0.0</ignitiondelay>",
                                                  "<ignitiondelay>NaN</ignitiondelay>"))
    imp = import_ork(design)
    words = list(imp.warnings) + list(getattr(imp, "stages_warnings", ()) or ())
    assert any("ignition: delay 'NaN' is not a number of seconds" in w for w in words), words


def _mutated(tmp_path, old: str, new: str, count: int = 1) -> Path:
    """The simple model rocket example with ``old`` replaced by ``new`` in its XML."""
    with zipfile.ZipFile(EXAMPLES / "A simple model rocket.ork") as source:
        xml = source.read("rocket.ork").decode("utf-8")
    assert xml.count(old) == count, old
    design = tmp_path / "mutated.ork"
    with zipfile.ZipFile(design, "w") as target:
        target.writestr("rocket.ork", xml.replace(old, new))
    return design


@pytest.mark.parametrize("old, new, words", [
    ("<name>Launch lug</name>\n                <id>1acfd7b9-e645-45da-8704-2e523297c942</id>\n"
     "                <instancecount>1<",
     "<name>Launch lug</name>\n                <id>1acfd7b9-e645-45da-8704-2e523297c942</id>\n"
     "                <instancecount>1e9<", "1e+09 instances"),
    ("<name>Launch lug</name>\n                <id>1acfd7b9-e645-45da-8704-2e523297c942</id>\n"
     "                <instancecount>1<",
     "<name>Launch lug</name>\n                <id>1acfd7b9-e645-45da-8704-2e523297c942</id>\n"
     "                <instancecount>-1e9<", "-1e+09 instances"),
    ("<fincount>3</fincount>", "<fincount>2.5</fincount>", "not a whole number"),
    ("<outerradius>0.0095</outerradius>", "<outerradius>-1</outerradius>", "below 0"),
], ids=["a-billion-launch-lugs", "minus-a-billion", "half-a-fin", "negative-radius"])
def test_impossible_components_are_refused(tmp_path, old, new, words):
    """Fuzzing: a billion launch lugs made a 448 t model rocket; 2.5 fins became 2."""
    with pytest.raises(InputError, match=re.escape(words)):
        import_ork(_mutated(tmp_path, old, new))


def test_a_tube_too_wide_for_its_bore_is_warned_of(tmp_path):
    imp = import_ork(_mutated(tmp_path, "<outerradius>0.0095</outerradius>",
                              "<outerradius>0.5</outerradius>"))
    assert any("does not fit the" in w and "500 mm" in w for w in imp.warnings), imp.warnings
