"""Read and check a vehicle file (YAML) into a :class:`~aerorep.vehicle.model.Vehicle`.

The file is read with PyYAML's safe loader. Every value is checked where it is
read, and every problem is raised as :class:`~aerorep.errors.InputError`
naming the file, the line, the key path (``fins[0].span``), what is wrong and
what is expected. Unknown keys are refused with a did-you-mean. Bare numbers
are SI (m, kg, s, N, rad); strings with units are converted by
:mod:`aerorep.io.units`.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np

from aerorep.constants import G0
from aerorep.errors import InputError, MotorFileError
from aerorep.io.drag_table import read_drag_table
from aerorep.io.yaml_source import describe, read_yaml, Reader
from aerorep.vehicle.geometry import (
    NOSE_SHAPES,
    PROFILES,
    Body,
    FinSet,
    Nose,
    Transition,
    Tube,
    default_nose_parameter,
    nose_parameter_range,
)
from aerorep.vehicle.model import (
    DISPERSION_KEYS,
    DISTRIBUTIONS,
    AeroOptions,
    Dispersion,
    Distribution,
    Recovery,
    DragOverride,
    DryMass,
    Environment,
    Launch,
    Propulsion,
    Requirements,
    Vehicle,
    Wind,
)
from aerorep.vehicle.motor import Motor

#: Largest fin count accepted in one fin set.
MAX_FIN_COUNT = 64
#: Largest fin span accepted, in diameters of the body at its widest: fins are 0.5 to 3
#: diameters; a boost glider's wing on a 13 mm pod reaches about 25.
MAX_SPAN_DIAMETERS = 50.0
#: Largest specific impulse [s] of a motor, thrust curve or constant thrust (solid and
#: hybrid motors: 150 to 300 s; liquid bipropellants up to about 460 s).
MAX_SPECIFIC_IMPULSE = 1000.0
#: Smallest specific impulse [s]: an eighth of black powder's 80 s, below which the
#: propellant mass cannot belong to the thrust curve (a thrust curve rebuilt from part of an
#: OpenRocket stage's stored burn gives 30 s).
MIN_SPECIFIC_IMPULSE = 10.0
#: Largest dry mass [kg] (a Saturn V's is about 2e5 kg).
MAX_DRY_MASS = 1e7
#: Shortest burn [s] (the shortest model-rocket motors burn about 0.1 s).
MIN_BURN_TIME = 1e-3
#: Most body parts accepted.
MAX_BODY_PARTS = 200
#: Default surface roughness, OpenRocket's "smooth paint" finish [m].
DEFAULT_ROUGHNESS = 20e-6
#: Relative tolerance for "this diameter matches the part before it".
DIAMETER_MATCH_RTOL = 1e-3
#: Smallest and largest body and fin dimension accepted [m]: far outside any rocket,
#: and keeping areas and volumes (squares, cubes) clear of underflow and overflow.
MIN_DIMENSION = 1e-5
MAX_DIMENSION = 1e4
#: Limits of :meth:`Reader.quantity` for a body or fin dimension.
DIMENSION = {"positive": True, "minimum": MIN_DIMENSION, "maximum": MAX_DIMENSION,
             "limit_text": "a dimension from 10 um to 10 km"}

TOP_KEYS = (
    "name", "description", "revision", "reference", "body", "fins",
    "surface_roughness", "mass", "motor", "drag", "aerodynamics", "launch", "environment",
    "requirements", "recovery", "dispersion",
)



# ---------------------------------------------------------------------------
# sections
# ---------------------------------------------------------------------------
def load_vehicle(path: str | Path) -> Vehicle:
    """Read, check and build the vehicle described by a YAML file.

    Parameters
    ----------
    path : str or Path
        The vehicle file. Relative paths inside it (motor, drag table) are
        relative to its folder.

    Returns
    -------
    Vehicle

    Raises
    ------
    InputError
        Anything wrong with the file, with file, line, key path and reason.
    """
    path = Path(path)
    data, lines, text, digest = read_yaml(path)
    return vehicle_from_data(path, data, lines, text, digest)


def vehicle_from_data(path: Path, data, lines: dict, text: str, digest: str) -> Vehicle:
    """The vehicle of a vehicle file's parsed ``data`` (:func:`load_vehicle` after reading
    the file), checked as the file is: a design sweep sets its values in ``data`` and
    reads them through here, to check each variant against the file's rules. ``lines``
    maps key paths to line numbers, ``text`` and ``digest`` are the file's."""
    r = Reader(path, lines)
    if isinstance(data, dict) and "stages" in data:
        from aerorep.errors import MultistageFileError

        raise MultistageFileError(
            "makes this a multi-stage vehicle file, which describes several configurations, "
            "not the one vehicle read here", file=r.path, key="stages", line=r.line(("stages",)),
            expected="a single-stage vehicle file (build, check, fly, coefficients and study "
                     "take a stages file; in Python, aerorep.load())")
    top = r.mapping(data, (), TOP_KEYS, "vehicle sections")

    name = r.text(top, "name", ())
    if not name.strip():
        raise r.error(("name",), "is empty", "the vehicle's name, e.g. 'Kestrel HPR'")
    body = _body(r, top)
    fins = _fins(r, top, body)
    ref = r.optional_mapping(top.get("reference"), ("reference",), ("diameter",),
                             "reference values")
    reference_diameter = r.quantity(ref, "diameter", ("reference",), "length", required=False,
                                    default=body.max_diameter, **DIMENSION)
    roughness = r.quantity(top, "surface_roughness", (), "length", required=False,
                           default=DEFAULT_ROUGHNESS, minimum=0.0, maximum=0.01,
                           limit_text="a roughness from 0 to 10 mm, e.g. 20 um")
    dry = _dry_mass(r, top, body)
    propulsion = _propulsion(r, top, body)
    check_dry_mass_holds_the_case(r, dry, propulsion)
    check_inertia_bounds(r, dry, body)
    vehicle = Vehicle(
        name=name,
        description=r.text(top, "description", (), required=False, max_length=2000),
        revision=r.text(top, "revision", (), required=False),
        body=body,
        fins=fins,
        reference_diameter=reference_diameter,
        surface_roughness=roughness,
        dry=dry,
        propulsion=propulsion,
        drag=_drag(r, top),
        launch=_launch(r, top),
        environment=_environment(r, top),
        requirements=_requirements(r, top),
        aerodynamics=_aerodynamics(r, top),
        source_file=str(path),
        source_sha256=digest,
        source_text=text,
        recovery=_recovery(r, top),
        dispersion=_dispersion(r, top, body),
    )
    return vehicle


def check_dry_mass_holds_the_case(r: Reader, dry: DryMass, propulsion: Propulsion,
                                  path: tuple = ()) -> None:
    """``mass.dry_mass`` includes the empty motor case: it cannot be less than the case's
    mass, the motor file's total less its propellant (when the file gives a total)."""
    motor = propulsion.motor
    if motor.total_mass is None:
        return
    case = motor.total_mass - motor.propellant_mass
    if dry.mass < case * (1 - 1e-9):
        raise r.error(path + ("mass", "dry_mass"),
                      f"is {dry.mass:.6g} kg, less than the empty motor case alone "
                      f"({case:.6g} kg: the motor file's total {motor.total_mass:.6g} kg less "
                      f"its {motor.propellant_mass:.6g} kg of propellant)",
                      "the mass of everything but the propellant, the motor case included")


def _body(r: Reader, top: dict) -> Body:
    if "body" not in top:
        raise r.error(("body",), "is missing", "a list of body parts, nose first")
    items = r.sequence(top["body"], ("body",), "body parts (nose, tube, transition)",
                       MAX_BODY_PARTS)
    if not items:
        raise r.error(("body",), "is empty", "a list of body parts, nose first")
    parts = []
    x = 0.0
    radius = 0.0
    for i, item in enumerate(items):
        path = ("body", i)
        if not isinstance(item, dict) or len(item) != 1:
            raise r.error(path, f"must be one of nose:, tube: or transition:, got {describe(item)}",
                          "e.g. '- tube: {length: 1.8 m, diameter: 0.1 m}'")
        (kind, spec), = item.items()
        kinds = ("nose", "tube", "transition")
        r.mapping(item, path, kinds, "one body part")
        ppath = path + (kind,)
        if kind == "nose":
            if i != 0:
                raise r.error(ppath, "a nose must be the first body part",
                              "nose first, then tubes and transitions")
            spec = r.mapping(spec, ppath, ("shape", "length", "diameter", "parameter"), "nose values")
            shape = r.choice(spec, "shape", ppath, NOSE_SHAPES)
            length = r.quantity(spec, "length", ppath, "length", **DIMENSION)
            diameter = r.quantity(spec, "diameter", ppath, "length", **DIMENSION)
            parameter = _shape_parameter(r, spec, ppath, shape)
            try:
                part = Nose(x_fore=x, length=length, fore_radius=0.0, aft_radius=diameter / 2,
                            shape=shape, parameter=parameter)
            except InputError as exc:
                raise r.error(ppath, exc.problem, exc.expected) from None
        elif i == 0:
            raise r.error(ppath, f"the first body part is a {kind}; the body must start with a nose",
                          "'- nose: {shape: ..., length: ..., diameter: ...}' first")
        elif kind == "tube":
            spec = r.mapping(spec, ppath, ("length", "diameter"), "tube values")
            length = r.quantity(spec, "length", ppath, "length", **DIMENSION)
            diameter = r.quantity(spec, "diameter", ppath, "length", **DIMENSION)
            _check_match(r, ppath + ("diameter",), diameter, 2 * radius, i)
            part = Tube(x_fore=x, length=length, fore_radius=radius, aft_radius=radius)
        else:
            spec = r.mapping(spec, ppath, ("length", "aft_diameter", "fore_diameter", "shape",
                                           "parameter"), "transition values")
            length = r.quantity(spec, "length", ppath, "length", **DIMENSION)
            aft = r.quantity(spec, "aft_diameter", ppath, "length", **DIMENSION)
            fore = r.quantity(spec, "fore_diameter", ppath, "length", required=False,
                              default=2 * radius, **DIMENSION)
            _check_match(r, ppath + ("fore_diameter",), fore, 2 * radius, i)
            shape = r.choice(spec, "shape", ppath, NOSE_SHAPES, default="conical")
            parameter = _shape_parameter(r, spec, ppath, shape)
            try:
                part = Transition(x_fore=x, length=length, fore_radius=radius,
                                  aft_radius=aft / 2, shape=shape, parameter=parameter)
            except InputError as exc:
                raise r.error(ppath, exc.problem, exc.expected) from None
        parts.append(part)
        x = part.x_aft
        radius = part.aft_radius
    return Body(parts=tuple(parts))


def _check_match(r: Reader, path: tuple, diameter: float, before: float, index: int) -> None:
    if abs(diameter - before) > DIAMETER_MATCH_RTOL * before:
        raise r.error(path, f"is {diameter:.6g} m but the part before it ends at "
                            f"{before:.6g} m diameter",
                      "parts that join: use a transition to change diameter")


def _shape_parameter(r: Reader, spec: dict, path: tuple, shape: str) -> float | None:
    bounds = nose_parameter_range(shape)
    default = default_nose_parameter(shape)
    if bounds is None:
        if spec.get("parameter") is not None:
            raise r.error(path + ("parameter",), f"the {shape} shape takes no parameter",
                          "no 'parameter' key")
        return None
    lo, hi = bounds
    if default is None and spec.get("parameter") is None:
        raise r.error(path + ("parameter",), f"is missing: the {shape} shape needs a parameter "
                                             "(rho / rho_tangent)",
                      "a number >= radius / length; 1 gives a tangent ogive")
    value = r.quantity(spec, "parameter", path, "number", required=False, default=default)
    if not lo <= value <= hi:
        raise r.error(path + ("parameter",), f"must be from {lo:g} to {hi:g} for the {shape} "
                                             f"shape, got {value:g}")
    return value


FIN_KEYS = ("count", "root_chord", "tip_chord", "span", "sweep", "sweep_angle", "thickness",
            "profile", "leading_edge", "cant")


def _fins(r: Reader, top: dict, body: Body) -> tuple[FinSet, ...]:
    items = top.get("fins")
    if items is None:
        return ()
    items = r.sequence(items, ("fins",), "fin sets", 16)
    fin_sets = []
    for i, spec in enumerate(items):
        path = ("fins", i)
        spec = r.mapping(spec, path, FIN_KEYS, "fin-set values")
        count = r.integer(spec, "count", path, minimum=1, maximum=MAX_FIN_COUNT)
        root = r.quantity(spec, "root_chord", path, "length", **DIMENSION)
        tip = r.quantity(spec, "tip_chord", path, "length", minimum=0.0, maximum=MAX_DIMENSION,
                         limit_text="a tip chord from 0 to 10 km")
        span = r.quantity(spec, "span", path, "length", **DIMENSION)
        if "sweep" in spec and "sweep_angle" in spec:
            raise r.error(path + ("sweep_angle",), "give either sweep or sweep_angle, not both")
        if "sweep_angle" in spec:
            angle = r.quantity(spec, "sweep_angle", path, "angle", minimum=math.radians(-80),
                               maximum=math.radians(80),
                               limit_text="a leading-edge sweep angle from -80 to 80 deg")
            sweep = span * math.tan(angle)
        else:
            sweep = r.quantity(spec, "sweep", path, "length", required=False, default=0.0)
            if abs(sweep) > body.length:
                raise r.error(path + ("sweep",), f"is {sweep:.6g} m, longer than the body "
                                                 f"({body.length:.6g} m)",
                              "the tip leading edge's offset from the root's, within the "
                              "body length")
        thickness = r.quantity(spec, "thickness", path, "length", minimum=0.0)
        if thickness >= root:
            raise r.error(path + ("thickness",), f"is {thickness:.6g} m, not less than the root "
                                                 f"chord {root:.6g} m", "a thin fin")
        profile = r.choice(spec, "profile", path, PROFILES, default="flat")
        leading_edge = r.quantity(spec, "leading_edge", path, "length", minimum=0.0)
        cant = r.quantity(spec, "cant", path, "angle", required=False, default=0.0,
                          minimum=math.radians(-15), maximum=math.radians(15),
                          limit_text="a cant angle from -15 to 15 deg")
        trailing = leading_edge + root
        if leading_edge + sweep < -1e-9 * body.length:
            key = "sweep_angle" if "sweep_angle" in spec else "sweep"
            raise r.error(path + (key,), f"puts the tip leading edge at "
                                         f"{leading_edge + sweep:.6g} m, ahead of the nose tip",
                          "a tip leading edge behind the nose tip: leading_edge + sweep >= 0")
        if trailing > body.length * (1 + 1e-9):
            raise r.error(path + ("leading_edge",),
                          f"puts the root trailing edge at {trailing:.6g} m, past the aft end "
                          f"of the body at {body.length:.6g} m",
                          f"leading_edge + root_chord <= {body.length:.6g} m")
        root_radius = float(body.radius_at(leading_edge + 0.5 * root))
        widest = body.max_diameter
        if span > MAX_SPAN_DIAMETERS * widest:
            raise r.error(path + ("span",), f"is {span:.6g} m, {span / widest:.3g} times the "
                                            f"body's {widest:.6g} m diameter",
                          f"a span up to {MAX_SPAN_DIAMETERS:g} body diameters "
                          f"({MAX_SPAN_DIAMETERS * widest:.6g} m)")
        try:
            fin_sets.append(FinSet(count=count, root_chord=root, tip_chord=tip, span=span,
                                   sweep=sweep, thickness=thickness, profile=profile,
                                   leading_edge=leading_edge, cant=cant,
                                   body_radius=root_radius))
        except InputError as exc:
            raise r.error(path, exc.problem, exc.expected) from None
    return tuple(fin_sets)


def _dry_mass(r: Reader, top: dict, body: Body) -> DryMass:
    path = ("mass",)
    if "mass" not in top:
        raise r.error(path, "is missing", "dry_mass, dry_cg, dry_pitch_inertia, dry_roll_inertia")
    spec = r.mapping(top["mass"], path, ("dry_mass", "dry_cg", "dry_pitch_inertia",
                                         "dry_roll_inertia"), "mass values")
    mass = r.quantity(spec, "dry_mass", path, "mass", positive=True, maximum=MAX_DRY_MASS,
                      limit_text=f"a dry mass up to {MAX_DRY_MASS:g} kg")
    cg = _position(r, spec, "dry_cg", path, body)
    pitch = r.quantity(spec, "dry_pitch_inertia", path, "inertia", positive=True)
    roll = r.quantity(spec, "dry_roll_inertia", path, "inertia", positive=True)
    return DryMass(mass=mass, cg=cg, pitch_inertia=pitch, roll_inertia=roll)


def check_inertia_bounds(r: Reader, dry: DryMass, body: Body, path: tuple = ()) -> None:
    """No mass on the vehicle lies farther than the body's length from the dry cg, so
    neither dry inertia can exceed m L^2 (a 1e308 kg m^2 inertia flew with a damping ratio
    of 0). ``body.length`` runs from the nose tip: a stage's bound is looser, never wrong."""
    bound = dry.mass * body.length**2
    for key, value in (("dry_pitch_inertia", dry.pitch_inertia),
                       ("dry_roll_inertia", dry.roll_inertia)):
        if value > bound:
            raise r.error(path + ("mass", key), f"is {value:.4g} kg m^2, more than the dry "
                          f"mass times the body length squared ({bound:.4g} kg m^2), which "
                          "no mass on the vehicle reaches",
                          "the inertia about the dry cg, e.g. m L^2 / 12 for a uniform rod")


def _position(r: Reader, spec: dict, key: str, path: tuple, body: Body, *,
              required: bool = True, default: float | None = None, slack: float = 0.0):
    value = r.quantity(spec, key, path, "length", required=required, default=default)
    if value is None:
        return None
    top = body.length * (1 + slack)
    if not 0.0 <= value <= top:
        raise r.error(path + (key,), f"is at {value:.6g} m, outside the vehicle "
                                     f"(0 to {body.length:.6g} m from the nose tip)",
                      "a position from the nose tip inside the body")
    return value


MOTOR_KEYS = ("thrust_curve", "designation", "thrust", "burn_time", "isp", "propellant_mass",
              "propellant_cg", "nozzle_exit", "thrust_misalignment", "grain_length",
              "grain_diameter", "nozzle_exit_diameter", "motor_folder")


#: Most motor files ``motor.motor_folder`` searches.
MAX_MOTOR_FILES = 2000


def _motor_in_folder(r: Reader, spec: dict, path: tuple) -> tuple[str, str]:
    """The .eng/.rse file in ``motor.motor_folder`` that holds ``motor.designation``, as a
    path relative to the vehicle file (the RASP or RockSim designation, exactly, or the
    common name such as K650 inside it, when only one file matches)."""
    from aerorep.errors import AerorepError
    from aerorep.io.eng import read_eng
    from aerorep.io.motor_file import MOTOR_FILE_SUFFIXES, read_motor_file

    key = path + ("motor_folder",)
    value = spec.get("motor_folder")
    if not isinstance(value, str) or not value.strip():
        raise r.error(key, f"must be a folder path, got {describe(value)}",
                      "a folder relative to the vehicle file")
    folder = (r.path.parent / value).resolve()
    if not folder.is_dir():
        problem = (f"'{value}' is a file, not a folder (a single motor file goes in "
                   "thrust_curve)" if folder.is_file() else
                   f"folder '{value}' not found (looked for {folder})")
        raise r.error(key, problem, "a folder of .eng or .rse motor files")
    designation = spec.get("designation")
    if not isinstance(designation, str) or not designation.strip():
        raise r.error(path + ("designation",), "is required with motor_folder",
                      "the motor's designation, e.g. 1997-K650-PK-21 or K650")
    files = sorted(p for p in folder.iterdir() if p.suffix.lower() in MOTOR_FILE_SUFFIXES)
    if len(files) > MAX_MOTOR_FILES:
        raise r.error(key, f"holds {len(files)} motor files", f"at most {MAX_MOTOR_FILES}")
    exact, partial, names, named = [], [], [], {}
    for file in files:
        try:
            motor = read_motor_file(file)
        except AerorepError:
            continue  # a file of several motors or a broken one: try the exact name below
        names.append(motor.designation)
        named[file] = motor.designation
        if motor.designation == designation:
            exact.append(file)
        elif designation.lower() in motor.designation.lower():
            partial.append(file)
    for file in files:
        if file in exact or file.suffix.lower() != ".eng":
            continue
        try:
            read_eng(file, designation=designation)
            exact.append(file)
        except AerorepError:
            pass
    found = exact or partial
    if len(found) != 1:
        problem = (f"no motor {designation!r} in {value}" if not found else
                   f"{len(found)} motor files match {designation!r}: "
                   + ", ".join(p.name for p in found[:6]))
        raise r.error(path + ("designation",), problem,
                      "one of " + ", ".join(sorted(set(names))[:12]) if names else
                      "a folder with the motor's .eng or .rse file")
    base = r.path.parent.resolve()
    rel = found[0].relative_to(base) if found[0].is_relative_to(base) else found[0]
    return str(rel), named.get(found[0], designation)


def _propulsion(r: Reader, top: dict, body: Body) -> Propulsion:
    from aerorep.io.motor_file import read_motor_file

    path = ("motor",)
    if "motor" not in top:
        raise r.error(path, "is missing", "thrust_curve: file.eng or file.rse, or thrust with burn_time or isp")
    spec = r.mapping(top["motor"], path, MOTOR_KEYS, "motor values")
    prop_mass = r.quantity(spec, "propellant_mass", path, "mass", required=False, positive=True)
    grain_length = r.quantity(spec, "grain_length", path, "length", required=False, positive=True)
    grain_diameter = r.quantity(spec, "grain_diameter", path, "length", required=False,
                                positive=True)
    nozzle_exit_diameter = r.quantity(spec, "nozzle_exit_diameter", path, "length",
                                      required=False, positive=True)
    grain_from_eng = False
    if "motor_folder" in spec:
        if "thrust_curve" in spec:
            raise r.error(path + ("motor_folder",), "cannot be given with thrust_curve",
                          "either a motor file, or a folder of them with the designation")
        found, exact_name = _motor_in_folder(r, spec, path)
        spec = dict(spec, thrust_curve=found, designation=exact_name)
    if "thrust_curve" in spec:
        for clash in ("thrust", "burn_time", "isp"):
            if clash in spec:
                raise r.error(path + (clash,), "cannot be given with thrust_curve",
                              "either a thrust curve or a constant thrust")
        eng = r.file_path(spec, "thrust_curve", path)
        designation = r.text(spec, "designation", path, required=False) or None
        try:
            motor = read_motor_file(eng, designation=designation)
        except MotorFileError as exc:
            if designation is not None and exc.line is None:  # the named motor is not there
                raise r.error(path + ("designation",), f"{exc.problem} (in {eng.name})",
                              exc.expected) from None
            raise
        if prop_mass is not None:
            try:
                motor = dataclasses.replace(motor, propellant_mass=prop_mass)
            except InputError as exc:
                raise r.error(path + ("propellant_mass",), exc.problem, exc.expected) from None
        if grain_length is None and grain_diameter is None and motor.diameter and motor.length:
            grain_length, grain_diameter = motor.length, motor.diameter
            grain_from_eng = True
    else:
        if "thrust" not in spec:
            raise r.error(path, "has no thrust_curve and no thrust",
                          "thrust_curve: file.eng or file.rse, or thrust with burn_time or isp")
        thrust = r.quantity(spec, "thrust", path, "force", positive=True)
        if prop_mass is None:
            raise r.error(path + ("propellant_mass",), "is missing", "a mass such as 2.5 kg")
        if ("burn_time" in spec) == ("isp" in spec):
            raise r.error(path, "needs exactly one of burn_time and isp with a constant thrust",
                          "burn_time: 4 s, or isp: 220 s")
        designation = r.text(spec, "designation", path, required=False)
        if "burn_time" in spec:
            burn = r.quantity(spec, "burn_time", path, "time", positive=True)
        else:
            isp = r.quantity(spec, "isp", path, "time", minimum=MIN_SPECIFIC_IMPULSE,
                             maximum=MAX_SPECIFIC_IMPULSE,
                             limit_text=f"a specific impulse of {MIN_SPECIFIC_IMPULSE:g} to "
                                        f"{MAX_SPECIFIC_IMPULSE:g} s")
        try:
            if "burn_time" in spec:
                motor = Motor.constant_thrust(thrust, burn, prop_mass,
                                              designation=designation or "constant thrust")
            else:
                motor = Motor.from_isp(thrust, isp, prop_mass,
                                       designation=designation or "constant thrust")
        except InputError as exc:
            key = "burn_time" if "burn_time" in spec else "isp"
            raise r.error(path + (key,), exc.problem, exc.expected) from None
    isp_curve = motor.total_impulse / (motor.propellant_mass * G0)
    if not MIN_SPECIFIC_IMPULSE <= isp_curve <= MAX_SPECIFIC_IMPULSE:
        key = ("isp" if "isp" in spec else "propellant_mass" if prop_mass is not None
               else "thrust_curve")
        raise r.error(path + (key,), f"gives a specific impulse of {isp_curve:.4g} s "
                                     f"({motor.total_impulse:.6g} N s from "
                                     f"{motor.propellant_mass:.6g} kg of propellant)",
                      f"a specific impulse of {MIN_SPECIFIC_IMPULSE:g} to "
                      f"{MAX_SPECIFIC_IMPULSE:g} s: check the thrust points and the "
                      "propellant mass")
    if not motor.burn_time >= MIN_BURN_TIME:
        key = "burn_time" if "burn_time" in spec else (
            "thrust_curve" if "thrust_curve" in spec or "motor_folder" in spec else "isp")
        raise r.error(path + (key,), f"gives a burn of {motor.burn_time:.3g} s",
                      f"a burn of at least {MIN_BURN_TIME * 1e3:g} ms")
    prop_cg = _position(r, spec, "propellant_cg", path, body)
    grain_key = "thrust_curve" if grain_from_eng else None
    grain_note = (" (the motor's size from the .eng header, used as the grain's; give "
                  "grain_length and grain_diameter to override)") if grain_from_eng else ""
    nozzle = _position(r, spec, "nozzle_exit", path, body, required=False, default=body.length,
                       slack=0.1)
    misalignment = r.quantity(spec, "thrust_misalignment", path, "angle", required=False,
                              default=0.0, minimum=0.0, maximum=math.radians(5),
                              limit_text="a misalignment from 0 to 5 deg (real motors: well "
                                         "under 1 deg)")
    if (grain_length is None) != (grain_diameter is None):
        missing = "grain_diameter" if grain_diameter is None else "grain_length"
        raise r.error(path + (missing,), "is missing (grain_length and grain_diameter go together)")
    if grain_length is not None:
        half = grain_length / 2
        if prop_cg - half < -1e-9 or prop_cg + half > body.length * 1.1:
            raise r.error(path + (grain_key or "grain_length",),
                          f"a grain {grain_length:.6g} m long centred at {prop_cg:.6g} m sticks "
                          f"out of the body{grain_note}")
        radius_there = float(body.radius_at(prop_cg))
        if grain_diameter / 2 > radius_there * (1 + 1e-9):
            raise r.error(path + (grain_key or "grain_diameter",),
                          f"grain diameter {grain_diameter:.6g} m is wider than the body "
                          f"({2 * radius_there:.6g} m) at the propellant cg{grain_note}")
    return Propulsion(motor=motor, propellant_cg=prop_cg, nozzle_exit=nozzle,
                      thrust_misalignment=misalignment, grain_length=grain_length,
                      grain_diameter=grain_diameter,
                      nozzle_exit_diameter=nozzle_exit_diameter)


def _drag(r: Reader, top: dict) -> DragOverride | None:
    path = ("drag",)
    spec = top.get("drag")
    if spec is None:
        return None
    spec = r.mapping(spec, path, ("table", "fit"), "drag override")
    if not spec:
        return None
    if len(spec) > 1:
        raise r.error(path, "give either a table or a fit, not both")
    if "fit" in spec:
        fpath = path + ("fit",)
        fit = r.mapping(spec["fit"], fpath, ("a", "c", "a_prime", "b_prime"),
                        "(14.2-17) coefficients")
        values = {k: r.quantity(fit, k, fpath, "number", minimum=0.0) for k in
                  ("a", "c", "a_prime", "b_prime")}
        return DragOverride(kind="fit", source="(14.2-17) fit from the vehicle file", **values)
    table = r.file_path(spec, "table", path)
    mach, cd = read_drag_table(table)
    return DragOverride(kind="table", source=str(table), mach=mach, cd=cd)



def _launch(r: Reader, top: dict) -> Launch:
    path = ("launch",)
    if "launch" not in top:
        raise r.error(path, "is missing", "rail_length, elevation, site_altitude")
    spec = r.mapping(top["launch"], path, ("rail_length", "elevation", "azimuth",
                                           "site_altitude"), "launch values")
    return Launch(
        rail_length=r.quantity(spec, "rail_length", path, "length", minimum=0.0, maximum=100.0,
                               limit_text="a rail from 0 to 100 m"),
        elevation=r.quantity(spec, "elevation", path, "angle", required=False,
                             default=math.pi / 2, minimum=math.radians(1),
                             maximum=math.pi / 2 + 1e-12,
                             limit_text="an elevation above the horizon from 1 to 90 deg"),
        azimuth=r.quantity(spec, "azimuth", path, "angle", required=False, default=0.0,
                           minimum=-2 * math.pi, maximum=2 * math.pi),
        site_altitude=r.quantity(spec, "site_altitude", path, "length", required=False,
                                 default=0.0, minimum=-400.0, maximum=8000.0,
                                 limit_text="a site altitude from -400 to 8000 m"),
    )


def _environment(r: Reader, top: dict) -> Environment:
    path = ("environment",)
    spec = r.optional_mapping(top.get("environment"), path, ("atmosphere", "wind"),
                              "environment values")
    atmosphere = r.choice(spec, "atmosphere", path, ("us1976",), default="us1976")
    wpath = path + ("wind",)
    wind_spec = r.optional_mapping(spec.get("wind"), wpath, ("speed", "direction", "profile"),
                                   "wind values")
    speed = r.quantity(wind_spec, "speed", wpath, "speed", required=False, default=0.0,
                       minimum=0.0, maximum=100.0, limit_text="a wind speed from 0 to 100 m/s")
    direction = r.quantity(wind_spec, "direction", wpath, "angle", required=False, default=0.0,
                           minimum=-2 * math.pi, maximum=2 * math.pi)
    altitudes = speeds = None
    if wind_spec.get("profile") is not None:
        if "speed" in wind_spec:
            raise r.error(wpath + ("speed",), "give either speed or profile, not both")
        ppath = wpath + ("profile",)
        rows = r.sequence(wind_spec["profile"], ppath, "{altitude, speed} points", 1000)
        if len(rows) < 2:
            raise r.error(ppath, "needs at least two points", "[{altitude: 0 m, speed: 3 m/s}, ...]")
        alt_list, speed_list = [], []
        for j, row in enumerate(rows):
            rp = ppath + (j,)
            row = r.mapping(row, rp, ("altitude", "speed"), "profile point")
            alt = r.quantity(row, "altitude", rp, "length", minimum=0.0)
            if alt_list and alt <= alt_list[-1]:
                raise r.error(rp + ("altitude",), "must rise from the point before")
            alt_list.append(alt)
            speed_list.append(r.quantity(row, "speed", rp, "speed", minimum=0.0, maximum=200.0))
        altitudes, speeds = np.array(alt_list), np.array(speed_list)
    return Environment(atmosphere=atmosphere,
                       wind=Wind(speed=speed, direction=direction, profile_altitude=altitudes,
                                 profile_speed=speeds))


REQUIREMENT_KINDS = {
    "static_margin_min": "number",
    "static_margin_max": "number",
    "rail_exit_speed_min": "speed",
    "damping_ratio_min": "number",
    "max_dynamic_pressure": "pressure",
    "max_q_alpha": "pressure",
}


#: Limits on the requirement values (the static margins may be negative: a check
#: of an unstable design is still a check).
REQUIREMENT_LIMITS = {
    "rail_exit_speed_min": {"minimum": 0.0},
    "damping_ratio_min": {"minimum": 0.0},
    "max_dynamic_pressure": {"positive": True},
    "max_q_alpha": {"positive": True},
}


def _requirements(r: Reader, top: dict) -> Requirements:
    path = ("requirements",)
    spec = r.optional_mapping(top.get("requirements"), path,
                              tuple(REQUIREMENT_KINDS) + ("stability_q_fraction",),
                              "requirement values")
    values = {key: r.quantity(spec, key, path, kind, required=False,
                              **REQUIREMENT_LIMITS.get(key, {}))
              for key, kind in REQUIREMENT_KINDS.items()}
    values["stability_q_fraction"] = r.quantity(
        spec, "stability_q_fraction", path, "number", required=False,
        default=Requirements().stability_q_fraction, minimum=0.0, maximum=1.0,
        limit_text="a fraction from 0 to 1 of the maximum dynamic pressure, e.g. 5 %")
    lo, hi = values["static_margin_min"], values["static_margin_max"]
    if lo is not None and hi is not None and lo >= hi:
        raise r.error(path + ("static_margin_max",), f"is {hi:g}, not above static_margin_min "
                                                     f"{lo:g}")
    return Requirements(**values)


def _aerodynamics(r: Reader, top: dict) -> AeroOptions:
    path = ("aerodynamics",)
    spec = r.optional_mapping(top.get("aerodynamics"), path, ("method_set", "design_mach"),
                              "aerodynamics options")
    return AeroOptions(
        method_set=r.choice(spec, "method_set", path, ("aerorep", "openrocket"),
                            default="aerorep"),
        design_mach=r.quantity(spec, "design_mach", path, "number", required=False,
                               positive=True, maximum=6.0,
                               limit_text="a Mach number above 0 and up to 6"),
    )


def _recovery(r: Reader, top: dict) -> Recovery | None:
    path = ("recovery",)
    if top.get("recovery") is None:
        return None
    spec = r.mapping(top["recovery"], path, ("cd_s", "deploy"), "recovery values")
    cd_s = r.quantity(spec, "cd_s", path, "area", positive=True, maximum=1e4,
                      limit_text="a parachute drag area C_D S such as 0.8 m^2")
    deploy = r.choice(spec, "deploy", path, ("apogee",), default="apogee")
    return Recovery(cd_s=cd_s, deploy=deploy)


#: Limits of the dispersed values (means, and the ends of a uniform range), by key.
DISPERSION_LIMITS = {
    "thrust_scale": {"positive": True, "maximum": 10.0, "limit_text": "a scale near 1"},
    "cd_scale": {"positive": True, "maximum": 10.0, "limit_text": "a scale near 1"},
    "cn_scale": {"positive": True, "maximum": 10.0, "limit_text": "a scale near 1"},
    "dry_mass": {"positive": True},
    "thrust_misalignment": {"minimum": -math.radians(5), "maximum": math.radians(5),
                            "limit_text": "a misalignment within 5 deg"},
    "fin_cant": {"minimum": -math.radians(15), "maximum": math.radians(15),
                 "limit_text": "a cant angle from -15 to 15 deg"},
    "launch_elevation": {"minimum": math.radians(1), "maximum": math.pi / 2 + 1e-12,
                         "limit_text": "an elevation above the horizon from 1 to 90 deg"},
    "wind_speed": {"minimum": 0.0, "maximum": 100.0,
                   "limit_text": "a wind speed from 0 to 100 m/s"},
}


#: Largest cp shift of the dispersion, a fraction of the body length (at three standard
#: deviations for a normal spread): the cp error found in validation is about a calibre.
CP_SHIFT_MAX_FRACTION = 0.25


#: Dispersed values whose draws beyond the nominal limits the sampling clips harmlessly:
#: an elevation past 90 deg (a vertical launch, [90 deg, 1 deg]) and a negative wind speed.
CLIPPED_HARMLESSLY = ("launch_elevation", "wind_speed")


def _check_three_sigma(r: Reader, dpath: tuple, key: str, mean: float, std: float,
                       limits: dict, body: Body) -> None:
    """A normal spread must keep mean +- 3 std inside what the nominal value may be: a
    wider one draws values the vehicle file would refuse (negative masses, cants beyond
    15 deg), which the dispersion could only clip or fly into divergence."""
    if not std > 0 or key in CLIPPED_HARMLESSLY:
        return
    lo, hi = mean - 3.0 * std, mean + 3.0 * std
    low = limits.get("minimum", 0.0 if limits.get("positive") else -math.inf)
    high = limits.get("maximum", math.inf)
    if key == "cp_shift":
        low, high = (-CP_SHIFT_MAX_FRACTION * body.length, CP_SHIFT_MAX_FRACTION * body.length)
    elif key == "dry_cg":
        low, high = 0.0, body.length
    positive = limits.get("positive", False)
    if lo < low or hi > high or (positive and lo <= 0.0):
        scale, unit = {"angle": (180.0 / math.pi, " deg"), "mass": (1.0, " kg"),
                       "length": (1.0, " m"), "speed": (1.0, " m/s")}.get(
                           DISPERSION_KEYS[key], (1.0, ""))

        def q(value: float) -> str:
            return f"{value * scale:.4g}{unit}"

        span = ("above 0" if positive and not math.isfinite(high) else
                f"from {q(low)} to {q(high)}" if math.isfinite(high) else f"above {q(low)}")
        most = min(mean - low if math.isfinite(low) else math.inf,
                   high - mean if math.isfinite(high) else math.inf) / 3.0
        raise r.error(dpath + (1,), f"standard deviation {q(std)} spreads the value to "
                      f"{q(lo)} .. {q(hi)} at 3 standard deviations, outside what it may be "
                      f"({span})", f"a standard deviation up to {q(max(most, 0.0))}")


def _dispersion(r: Reader, top: dict, body: Body) -> Dispersion | None:
    path = ("dispersion",)
    if top.get("dispersion") is None:
        return None
    spec = r.mapping(top["dispersion"], path, tuple(DISPERSION_KEYS), "dispersed inputs")
    values = {}
    for key, kind in DISPERSION_KEYS.items():
        if spec.get(key) is None:
            continue
        kpath = path + (key,)
        item = r.mapping(spec[key], kpath, tuple(DISTRIBUTIONS), "one distribution")
        if len(item) != 1:
            raise r.error(kpath, f"must name exactly one distribution, got {len(item)}",
                          "{normal: [mean, std]} or {uniform: [low, high]}")
        (dist, pair), = item.items()
        dpath = kpath + (dist,)
        names = DISTRIBUTIONS[dist]
        pair = r.sequence(pair, dpath, f"two values ({names[0]}, {names[1]})", 2)
        if len(pair) != 2:
            raise r.error(dpath, f"must have two values ({names[0]}, {names[1]}), got "
                                 f"{len(pair)}", f"[{names[0]}, {names[1]}]")
        limits = DISPERSION_LIMITS.get(key, {})
        data = dict(enumerate(pair))
        a = r.quantity(data, 0, dpath, kind, **limits)
        if dist == "normal":
            b = r.quantity(data, 1, dpath, kind, minimum=0.0,
                           limit_text="a standard deviation >= 0")
        else:
            b = r.quantity(data, 1, dpath, kind, **limits)
            if b < a:
                raise r.error(dpath + (1,), "the high end is below the low end", "[low, high]")
        if dist == "normal":
            _check_three_sigma(r, dpath, key, a, b, limits, body)
        if key == "cp_shift" and dist == "uniform":
            for value, index in ((a, 0), (b, 1)):
                if abs(value) > CP_SHIFT_MAX_FRACTION * body.length:
                    raise r.error(dpath + (index,), f"moves the cp by {value:.6g} m, more than "
                                  f"{CP_SHIFT_MAX_FRACTION:g} of the body length "
                                  f"({body.length:.6g} m)",
                                  f"a shift within {CP_SHIFT_MAX_FRACTION * body.length:.6g} m")
        if key == "dry_cg":
            ends = ((a, 0), (b, 1)) if dist == "uniform" else ((a, 0),)
            for value, index in ends:
                if not 0.0 <= value <= body.length:
                    raise r.error(dpath + (index,), f"is at {value:.6g} m, outside the vehicle "
                                                    f"(0 to {body.length:.6g} m)")
        values[key] = Distribution(kind=dist, a=a, b=b)
    return Dispersion(**values)
