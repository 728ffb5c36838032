"""The ``aerorep`` command.

Exit codes: 0 success, 2 bad input (the message says file, line, key path and
what is expected), 1 an internal error (a bug: please report it with the
input that caused it; ``--debug`` shows the traceback) or, for ``aerorep
validate``, a validation case outside its tolerance.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import re
import signal
import sys
import time
from pathlib import Path

EXIT_OK = 0
EXIT_INTERNAL = 1
EXIT_BAD_INPUT = 2


def _progress(quiet: bool):
    start = time.monotonic()

    def say(message: str) -> None:
        if not quiet:
            print(f"[{time.monotonic() - start:6.1f} s] {message}", file=sys.stderr, flush=True)

    return say


def _cmd_check(args) -> int:
    from aerorep.errors import InputError
    from aerorep.io.load import load
    from aerorep.vehicle.stack import Stack

    try:
        vehicle = load(args.vehicle)
    except InputError as exc:
        if args.format != "json":
            raise
        # a script asked for JSON: the error as JSON on stdout too (the message on stderr)
        print(json.dumps({"file": str(args.vehicle), "ok": False, "error": str(exc),
                          "problem": exc.problem, "error_file": exc.file, "key": exc.key,
                          "line": exc.line, "expected": exc.expected}))
        raise
    if isinstance(vehicle, Stack):
        if args.format == "json":
            print(json.dumps({"file": str(args.vehicle), "ok": True, "vehicle": vehicle.name,
                              "stages": len(vehicle.stages),
                              "input_sha256": vehicle.source_sha256}))
        else:
            print(f"{args.vehicle}: ok ({vehicle.name}; {len(vehicle.stages)} stages, "
                  f"{len(vehicle.configurations)} configurations)")
        return EXIT_OK
    if args.format == "json":
        print(json.dumps({"file": str(args.vehicle), "ok": True, "vehicle": vehicle.name,
                          "input_sha256": vehicle.source_sha256}))
    else:
        print(f"{args.vehicle}: ok ({vehicle.name}; {len(vehicle.body.parts)} body parts, "
              f"{len(vehicle.fins)} fin sets, motor {vehicle.motor.designation})")
    return EXIT_OK


def _cmd_build(args) -> int:
    from aerorep import parallel
    from aerorep.report.pdf import pdf_renderer

    say = _progress(args.quiet)
    # WeasyPrint loads in a second process, forked before the rest of aerorep is imported,
    # while the vehicle file is read and computed
    with parallel.lanes(args.jobs), pdf_renderer(not args.no_pdf) as pdf:
        from aerorep.build import build_report

        say(f"reading {args.vehicle}")
        vehicle, imported = _load(args.vehicle, args.motor_dir, with_import=True)
        out = build_report(vehicle, args.output, pdf=pdf if pdf is not None else False,
                           progress=say, openrocket=imported, jobs=args.jobs)
    say(f"wrote {out}/")
    print(str(out))
    return EXIT_OK


def _positive_int(text: str) -> int:
    text = text.strip()
    if not (text.isascii() and text.isdigit()) or int(text) < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number of processes, 1 or more, "
                                         f"got {text[:40]!r}")
    return int(text)


#: The command-line lists: (example, lowest, highest, unit words) by option.
LIST_OPTIONS = {"--mach": ("0.3,0.8,2.0", 0.0, 6.0, "Mach numbers from 0 to 6"),
                "--alpha": ("0,4,8", -30.0, 30.0, "angles of attack in degrees, within +-30")}


def _join_negative_lists(argv: list[str]) -> list[str]:
    """``--alpha -4,0,4`` as ``--alpha=-4,0,4``.

    argparse reads a value that starts with "-" as an option unless it is one
    plain negative number, so a list that starts with a negative angle would
    end in "expected one argument". Only the options of :data:`LIST_OPTIONS`
    whose range admits negative values are joined, and only to a value that
    starts like a negative number.
    """
    negative = {name for name, (_, low, _, _) in LIST_OPTIONS.items() if low < 0}
    out, i = [], 0
    while i < len(argv):
        token = argv[i]
        if token == "--":
            out.extend(argv[i:])
            break
        if (token in negative and i + 1 < len(argv)
                and re.match(r"-\.?\d", argv[i + 1])):
            out.append(f"{token}={argv[i + 1]}")
            i += 2
            continue
        out.append(token)
        i += 1
    return out


def _parse_list(text: str, what: str) -> list[float]:
    """A comma-separated list of numbers of the option ``what`` (:data:`LIST_OPTIONS`),
    each checked against the option's range, the option named in every message."""
    import math

    from aerorep.errors import InputError

    example, low, high, words = LIST_OPTIONS[what]
    expected = f"{words}, comma-separated, e.g. {example}"
    items = [v.strip() for v in text.split(",")]
    if not any(items):
        raise InputError("is empty", key=what, expected=expected)
    if not all(items):
        raise InputError(f"has an empty item in {text!r}", key=what, expected=expected)
    try:
        values = [float(v) for v in items]
    except ValueError:
        raise InputError(f"cannot read {text!r} as a comma-separated list of numbers "
                         "(plain numbers, no units)", key=what, expected=expected) from None
    bad = [v for v in values if not (math.isfinite(v) and low <= v <= high)]
    if bad:
        raise InputError(f"{bad[0]:g} is outside {low:g} to {high:g}", key=what,
                         expected=expected)
    return values


def _cmd_coefficients(args) -> int:
    import numpy as np

    from aerorep.results import coefficient_frame

    vehicle = _configuration(_load(args.vehicle, args.motor_dir), args.configuration)
    mach = _parse_list(args.mach, "--mach")
    alpha = np.radians(_parse_list(args.alpha, "--alpha"))
    method = "openrocket" if args.openrocket_compatible else None
    if args.cg is not None and not 0.0 <= args.cg <= vehicle.length:
        from aerorep.errors import InputError

        raise InputError(f"is {args.cg:g} m, outside the vehicle (0 to {vehicle.length:.6g} m "
                         "from the nose tip)", key="--cg",
                         expected="a position from the nose tip inside the body, e.g. "
                                  f"{0.5 * vehicle.length:.3g} or '{500 * vehicle.length:.0f} mm'")
    _table, frame = coefficient_frame(vehicle, mach, alpha, x_ref=args.cg, method_set=method,
                                      power_on=args.power_on)
    # keep the rows the user asked for (0 deg is always computed, for the slopes)
    wanted = np.isin(np.round(frame["alpha"].to_numpy(), 12), np.round(alpha, 12))
    frame = frame[wanted]
    if args.format == "csv":
        sys.stdout.write(frame.to_csv(index=False, float_format="%.10g"))
    else:
        print(json.dumps(json.loads(frame.to_json(orient="records", double_precision=10)),
                         indent=1))
    return EXIT_OK


def _load(path: Path, motor_dirs=(), *, with_import: bool = False):
    """A vehicle from a vehicle file, or from an OpenRocket design through the importer.

    For an ``.ork`` whose motor file is not found, the thrust curve OpenRocket stored in
    the design's simulation is used (with a warning). ``with_import`` also returns the
    :class:`~aerorep.io.ork.OrkImport` (None for a vehicle file).
    """
    from aerorep.io.vehicle_yaml import load_vehicle

    _check_motor_dirs(motor_dirs)

    if path.suffix.lower() != ".ork":
        from aerorep.io.load import load

        if motor_dirs:
            print(f"aerorep: {path.name}: warning: --motor-dir is ignored: it is for OpenRocket "
                  ".ork designs; a vehicle file names its motor with motor.thrust_curve or "
                  "motor.motor_folder", file=sys.stderr)
        vehicle = load(path)  # a vehicle file or a stages file, whichever it is
        return (vehicle, None) if with_import else vehicle
    import re
    import tempfile

    from aerorep.io.ork import import_ork
    from aerorep.io.ork_motor import eng_from_stored

    imported = import_ork(path, motor_dirs=tuple(motor_dirs) + (path.parent,))
    with tempfile.TemporaryDirectory(prefix="aerorep-ork-") as tmp:
        yaml_text = imported.yaml_text
        motor = imported.motor
        placeholder = re.search(r"^\s*thrust_curve:\s*(motors/\S+\.eng)\s*$", yaml_text, re.MULTILINE)
        warnings = list(imported.warnings)
        if motor is not None and motor.eng_file is None and placeholder:
            eng = eng_from_stored(imported, motor)
            if eng is not None:
                target = Path(tmp) / placeholder.group(1)
                target.parent.mkdir(parents=True, exist_ok=True)
                target.write_text(eng, encoding="utf-8")
                warnings = [w for w in warnings if "no .eng file found" not in w]
                warnings.append(f"no .eng file found for motor {motor.designation}: its thrust "
                                "curve was rebuilt from OpenRocket's stored simulation (give "
                                "--motor-dir with the motor's .eng to use the real one)")
            elif eng is None:
                from aerorep.errors import InputError

                raise InputError(f"no .eng file found for motor {motor.manufacturer} "
                                 f"{motor.designation}, and the design stores no simulated "
                                 "thrust to rebuild it from", file=path,
                                 expected="--motor-dir FOLDER with its RASP .eng file")
        yaml_path = Path(tmp) / (path.stem + ".yaml")
        vehicle = None
        if getattr(imported, "stages_yaml_text", None):
            from aerorep.errors import AerorepError
            from aerorep.io.ork_motor import placeholder_path, stage_windows
            from aerorep.io.stages_yaml import load_stack

            windows = stage_windows(imported)
            for m in imported.motors:  # each stage's motor from its own stored burn
                target = Path(tmp) / placeholder_path(m)
                if m.eng_file is None and m.stage in windows and m is not motor:
                    # the stages file's dry masses hold no case for a motor without a file
                    eng = eng_from_stored(imported, m, windows[m.stage], with_case=False)
                    if eng is not None:
                        target.parent.mkdir(parents=True, exist_ok=True)
                        target.write_text(eng, encoding="utf-8")
                        warnings.append(f"stage {m.stage + 1} motor {m.designation}: thrust "
                                        "rebuilt from OpenRocket's stored burn of that stage")
            if motor is not None and motor.eng_file is None and motor.stage in windows \
                    and len(windows) > 1:
                eng = eng_from_stored(imported, motor, windows[motor.stage], with_case=False)
                if eng is not None:
                    (Path(tmp) / placeholder_path(motor)).write_text(eng, encoding="utf-8")

            yaml_path.write_text(imported.stages_yaml_text, encoding="utf-8")
            try:
                vehicle = load_stack(yaml_path)
                # the stack holds every stage: the top-stage-only notes no longer apply
                warnings = [w for w in warnings if "is not in this vehicle file" not in w]
                warnings += list(getattr(imported, "stages_warnings", ()) or ())
            except AerorepError as exc:
                text = str(exc).replace(str(yaml_path), "the stages file imported from it")
                warnings.append(f"the stages could not be flown as a stack ({text}); the top "
                                "stage alone is used")
        for warning in dict.fromkeys(warnings):
            print(f"aerorep: {path.name}: warning: {warning}", file=sys.stderr)
        if vehicle is None:
            yaml_path.write_text(yaml_text, encoding="utf-8")
            from aerorep.errors import InputError

            try:
                vehicle = load_vehicle(yaml_path)
            except InputError as exc:
                if exc.file is None or Path(exc.file) != yaml_path:
                    raise
                # name the design, not the temporary vehicle file the user never sees
                where = "" if exc.line is None else f" (line {exc.line}, as `aerorep " \
                    "import` writes it)"
                raise type(exc)(f"in the vehicle file imported from it{where}: {exc.problem}",
                                file=path, key=exc.key, expected=exc.expected) from None
    return (vehicle, imported) if with_import else vehicle


def _configuration(vehicle, number: int):
    """Configuration ``number`` (1: the whole stack) of a Stack; a Vehicle as it is."""
    from aerorep.errors import InputError
    from aerorep.vehicle.stack import Stack

    if not isinstance(vehicle, Stack):
        if number != 1:
            raise InputError(f"is {number}, but a single-stage vehicle has one configuration",
                             key="--configuration", expected="1")
        return vehicle
    if not 1 <= number <= len(vehicle.configurations):
        raise InputError(f"is {number}; {vehicle.name} has {len(vehicle.configurations)} "
                         "configurations", key="--configuration",
                         expected=f"1 to {len(vehicle.configurations)}")
    return vehicle.configurations[number - 1]


#: Suffixes of the files aerorep reads (vehicle files, OpenRocket designs, motor curves):
#: a ``--csv`` output never replaces one (``aerorep fly --csv v.yaml`` would lose a vehicle).
_READ_SUFFIXES = (".yaml", ".yml", ".ork", ".eng", ".rse")


def _check_output_file(out: Path, inputs, *, force: bool | None, option: str,
                       renames: bool = True) -> None:
    """Refuse an output file that would replace an input or that lies in a missing folder;
    one written by renaming a temporary file over it (``renames``) must not be a device,
    fifo, link or folder either (a ``--csv /dev/stdout`` is written to, not replaced);
    with ``force`` False, also one that exists."""
    from aerorep.errors import InputError

    if not out.parent.is_dir():
        raise InputError(f"is in {out.parent}, which is not an existing folder", file=out,
                         key=option, expected="a file in an existing folder")
    if out.exists() or out.is_symlink():
        for given in inputs:
            if Path(given).exists() and out.exists() and os.path.samefile(out, given):
                raise InputError("is an input of this command; it would be overwritten",
                                 file=out, key=option, expected="another output file")
        if option == "--csv" and out.suffix.lower() in _READ_SUFFIXES:
            raise InputError(f"exists and is a {out.suffix} file, of a kind aerorep reads, not "
                             "the CSV it writes; it is not replaced", file=out, key=option,
                             expected="a new file or an existing .csv")
        if renames and (out.is_symlink() or not out.is_file()):
            raise InputError("exists and is not a regular file (a folder, device, fifo or "
                             "link), which aerorep does not replace", file=out, key=option,
                             expected="a new file or a regular one")
        if force is False:
            raise InputError("exists; give --force to replace it", file=out)


def _input_paths(vehicle) -> list[str]:
    """The files a vehicle (or every configuration of a Stack) was read from: its motor
    files and drag table."""
    from aerorep.vehicle.stack import Stack

    out = []
    for v in vehicle.configurations if isinstance(vehicle, Stack) else (vehicle,):
        out.append(v.motor.source)
        if v.drag is not None and v.drag.kind == "table":
            out.append(v.drag.source)
    return [path for path in out if path]


def _check_motor_dirs(motor_dirs) -> None:
    from aerorep.errors import InputError

    for folder in motor_dirs:
        if not Path(folder).is_dir():
            raise InputError("is not an existing folder", file=folder, key="--motor-dir",
                             expected="a folder of .eng or .rse motor files")


def _cmd_import(args) -> int:
    from aerorep.io.ork import import_ork

    out = args.output
    _check_motor_dirs(args.motor_dir)
    if out is not None:
        _check_output_file(out, [args.design, *args.motor_dir], force=args.force,
                           option="-o")
    imported = import_ork(args.design, motor_dirs=tuple(args.motor_dir) + (args.design.parent,),
                          yaml_dir=None if out is None else out.parent)
    for warning in imported.warnings:
        print(f"aerorep: {args.design.name}: warning: {warning}", file=sys.stderr)
    if out is None:
        sys.stdout.write(imported.yaml_text)
    else:
        tmp = out.with_name(f".{out.name}.tmp")
        tmp.write_text(imported.yaml_text, encoding="utf-8")
        tmp.replace(out)
        print(str(out))
    return EXIT_OK


def _length_argument(text: str) -> float:
    """argparse type of a length option: a number of metres or a quantity with a unit."""
    from aerorep.errors import InputError
    from aerorep.io.units import to_si

    try:
        return to_si(text, "length")
    except InputError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def _cmd_study(args) -> int:
    from aerorep.results import zero_lift_drag_function
    from aerorep.studies.drag_loss import parse_range, vehicle_drag_loss_study

    from aerorep.vehicle.stack import Stack

    vehicle = _load(args.vehicle, args.motor_dir)
    psi0 = parse_range(args.psi0, option="--psi0")
    k = parse_range(args.K, option="--K")
    check_study_grid(psi0, k)
    if isinstance(vehicle, Stack):
        print(f"aerorep: {args.vehicle.name}: note: the drag-loss study of a multi-stage "
              "vehicle is of configuration 1, the whole stack on the first motor with the "
              "upper stages as inert mass (as in its report)", file=sys.stderr)
        vehicle = vehicle.configurations[0]
    study = vehicle_drag_loss_study(vehicle, zero_lift_drag_function(vehicle), psi0=psi0,
                                    K_m2_per_MN=k)
    data = study.to_json_dict()
    if args.format == "json":
        print(json.dumps(data, indent=1))
    else:
        print(_drag_loss_text(vehicle.name, data))
    return EXIT_OK


def _drag_loss_text(name: str, data: dict) -> str:
    """The drag-loss study as text: the grid (a row per psi0, a column per K), then the
    best constant thrust and the impulsive shot of each K."""
    ks = data["K_m2_per_MN"]
    lines = [f"{name}: culmination altitude [km] of a vertical ascent, constant thrust",
             "psi0 \\ K [m2/MN]" + "".join(f"{k:>10.4g}" for k in ks)]
    for j, p in enumerate(data["psi0"]):
        cells = "".join(f"{row[j] / 1e3:>10.4g}" if row[j] is not None else f"{'—':>10}"
                        for row in data["culmination_altitude_m"])
        lines.append(f"{p:>16.4g}" + cells)
    lines += ["", "K [m2/MN]  optimum psi0  altitude there [km]  impulsive shot [km]"]
    for k, opt, alt, imp in zip(ks, data["optimum_psi0"], data["optimum_altitude_m"],
                                data["impulsive_shot_altitude_m"]):
        opt_text = "—" if opt is None else f"{opt:.3g}"
        alt_text = "—" if opt is None or alt is None else f"{alt / 1e3:.4g}"
        lines.append(f"{k:9.3g}  {opt_text:>12}  {alt_text:>19}  {imp / 1e3:19.4g}")
    if any(opt is None for opt in data["optimum_psi0"]):
        lines.append("—: no optimum inside the searched psi0 (the altitude still rises at its "
                     "top): the impulsive shot is the limit")
    return "\n".join(lines)


#: Most points of a drag-loss study's psi0 x K grid (about 0.2 ms each).
MAX_STUDY_POINTS = 50_000
#: Largest drag parameter K a study takes [m^2/MN] (a 20 g model rocket on an 18 mm body
#: has about 1300).
MAX_STUDY_K = 1e5


def check_study_grid(psi0, k) -> None:
    """Refuse a drag-loss grid with more than :data:`MAX_STUDY_POINTS` points, or a K
    beyond :data:`MAX_STUDY_K`."""
    from aerorep.errors import InputError

    if psi0.size * k.size > MAX_STUDY_POINTS:
        raise InputError(f"with --K makes a grid of {psi0.size} x {k.size} = "
                         f"{psi0.size * k.size} points", key="--psi0",
                         expected=f"at most {MAX_STUDY_POINTS} points in all")
    if float(psi0.min()) <= 0.0:
        raise InputError(f"starts at {float(psi0.min()):g}", key="--psi0",
                         expected="thrust-to-weight ratios above 0, e.g. 1.5:10:40")
    if float(k.min()) < 0.0:
        raise InputError(f"starts at {float(k.min()):g} m^2/MN", key="--K",
                         expected="drag parameters K of 0 or more, e.g. 0:30:8")
    if float(k.max()) > MAX_STUDY_K:
        raise InputError(f"reaches {float(k.max()):.4g} m^2/MN", key="--K",
                         expected=f"a drag parameter K of at most {MAX_STUDY_K:g} m^2/MN")


def _cmd_fly(args) -> int:
    """Fly the vehicle and print the flight's summary (the summary.json flight keys)."""
    import dataclasses

    from aerorep.report.flight_section import flight_summary
    from aerorep.vehicle.stack import Stack

    vehicle = _load(args.vehicle, args.motor_dir)
    if args.csv is not None:
        _check_output_file(args.csv, [args.vehicle, *_input_paths(vehicle)], force=None,
                           option="--csv", renames=False)
    if isinstance(vehicle, Stack):
        from aerorep.results_stack import compute_stack_results

        stacked = compute_stack_results(vehicle, wind=not args.no_wind, wind_study=False)
        data = {k: _json_number(v) for k, v in stacked.summary().items()}
        if args.csv is not None:
            stacked.flight.to_csv(args.csv)
        _print_flight_warnings(args.vehicle, getattr(stacked.flight, "warnings", ()))
        print(json.dumps(data, indent=1) if args.format == "json" else _text(data))
        return EXIT_OK
    from aerorep.results import compute_results

    if args.no_wind:
        env = vehicle.environment
        vehicle = dataclasses.replace(vehicle, environment=dataclasses.replace(
            env, wind=dataclasses.replace(env.wind, speed=0.0, profile_altitude=None,
                                          profile_speed=None)))
    results = compute_results(vehicle)
    data = flight_summary(results)
    if args.csv is not None:
        results.flight.to_csv(args.csv)
    _print_flight_warnings(args.vehicle, results.flight.warnings)
    print(json.dumps(data, indent=1) if args.format == "json" else _text(data))
    return EXIT_OK


def _print_flight_warnings(vehicle_path, warnings) -> None:
    """The flight's warnings (tables left, a drag table flown past its end) on stderr, as
    the report's section 'Flight' lists them: stdout stays the summary alone."""
    for warning in dict.fromkeys(warnings):
        print(f"aerorep: {Path(vehicle_path).name}: warning: {warning}", file=sys.stderr)


def _json_number(value):
    import math

    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _text(data: dict, indent: str = "") -> str:
    lines = []
    for key, value in data.items():
        if isinstance(value, dict):
            lines.append(f"{indent}{key}:")
            lines.append(_text(value, indent + "  "))
        elif isinstance(value, float):
            lines.append(f"{indent}{key:32s} {value:.6g}")
        else:
            lines.append(f"{indent}{key:32s} {value}")
    return "\n".join(lines)


def _cmd_motor(args) -> int:
    from aerorep.io.motor_file import read_motor_file

    motor = read_motor_file(args.file, designation=args.designation)
    info = {
        "designation": motor.designation,
        "manufacturer": motor.manufacturer,
        "total_impulse_n_s": motor.total_impulse,
        "burn_time_s": motor.burn_time,
        "average_thrust_n": motor.average_thrust,
        "max_thrust_n": motor.max_thrust,
        "propellant_mass_kg": motor.propellant_mass,
        "specific_impulse_s": motor.specific_impulse,
        "points": len(motor.time),
    }
    if args.format == "json":
        print(json.dumps(info, indent=2))
    else:
        for key, value in info.items():
            print(f"{key:22s} {value:.6g}" if isinstance(value, float) else f"{key:22s} {value}")
    from aerorep.io.vehicle_yaml import MAX_SPECIFIC_IMPULSE, MIN_SPECIFIC_IMPULSE

    if not MIN_SPECIFIC_IMPULSE <= motor.specific_impulse <= MAX_SPECIFIC_IMPULSE:
        side = "above" if motor.specific_impulse > MAX_SPECIFIC_IMPULSE else "below"
        bound = MAX_SPECIFIC_IMPULSE if side == "above" else MIN_SPECIFIC_IMPULSE
        print(f"aerorep: {args.file}: warning: a specific impulse of "
              f"{motor.specific_impulse:.4g} s is {side} {bound:g} s; a vehicle "
              "file with this motor is refused (check the thrust points and the propellant "
              "mass in the header)", file=sys.stderr)
    return EXIT_OK


def _cmd_atmosphere(args) -> int:
    import numpy as np

    from aerorep.atmosphere import us1976

    state = us1976(np.asarray(args.altitude, dtype=float))
    rows = [
        {"altitude_m": float(h), "temperature_k": float(t), "pressure_pa": float(p),
         "density_kg_m3": float(r), "speed_of_sound_m_s": float(a),
         "dynamic_viscosity_pa_s": float(m)}
        for h, t, p, r, a, m in zip(np.atleast_1d(state.altitude), np.atleast_1d(state.temperature),
                                    np.atleast_1d(state.pressure), np.atleast_1d(state.density),
                                    np.atleast_1d(state.speed_of_sound),
                                    np.atleast_1d(state.dynamic_viscosity))
    ]
    if args.format == "json":
        print(json.dumps(rows, indent=2))
    else:
        print(f"{'h [m]':>10} {'T [K]':>9} {'p [Pa]':>12} {'rho [kg/m3]':>12} {'a [m/s]':>8} "
              f"{'mu [Pa s]':>11}")
        for row in rows:
            print(f"{row['altitude_m']:10.1f} {row['temperature_k']:9.3f} "
                  f"{row['pressure_pa']:12.5g} {row['density_kg_m3']:12.5g} "
                  f"{row['speed_of_sound_m_s']:8.2f} {row['dynamic_viscosity_pa_s']:11.5g}")
    return EXIT_OK


def build_parser() -> argparse.ArgumentParser:
    from aerorep import __version__

    parser = argparse.ArgumentParser(
        prog="aerorep",
        description="Rocket aerodynamics, flight and stability engineering reports.",
        epilog="Exit codes: 0 ok, 2 bad input, 1 internal error (or, for validate, a "
               "failed validation case).")
    parser.add_argument("--version", action="version", version=f"aerorep {__version__}")
    parser.add_argument("--debug", action="store_true",
                        help="show the Python traceback of an internal error")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--debug", action="store_true", default=argparse.SUPPRESS,
                        help="show the Python traceback of an internal error")

    p = sub.add_parser("build", parents=[common], help="build the report of a vehicle file")
    p.add_argument("vehicle", type=Path, help="vehicle file (.yaml), or an OpenRocket design (.ork)")
    p.add_argument("-o", "--output", type=Path, default=None,
                   help="report folder (default: reports/<vehicle name>/)")
    p.add_argument("--motor-dir", type=Path, action="append", default=[],
                   help="folder of .eng motor files for an .ork design (repeatable)")
    p.add_argument("--no-pdf", action="store_true", help="write the HTML and JSON only")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress messages on stderr")
    p.add_argument("-j", "--jobs", type=_positive_int, default=None, metavar="N",
                   help="1 computes everything in one process; 2 or more lets the build "
                        "run its independent steps in forked workers (default: 2 where "
                        "there are 2 cores and forking is safe, or AEROREP_JOBS)")
    p.set_defaults(func=_cmd_build)

    p = sub.add_parser("check", parents=[common],
                       help="check a vehicle file without computing anything")
    p.add_argument("vehicle", type=Path)
    p.add_argument("--format", choices=("text", "json"), default="text")
    p.set_defaults(func=_cmd_check)

    p = sub.add_parser("coefficients", parents=[common],
                       help="normal force, centre of pressure, moment and damping coefficients "
                            "over Mach and alpha")
    p.add_argument("vehicle", type=Path)
    p.add_argument("--mach", default="0.3,0.8,1.2,2.0", help="comma-separated Mach numbers, 0 to 6")
    p.add_argument("--alpha", default="0",
                   help="comma-separated angles of attack [deg], e.g. -4,0,4")
    p.add_argument("--cg", type=_length_argument, default=None,
                   help="moment reference point from the nose tip: metres, or a length with "
                        "its unit ('1250 mm', '49 in'); default the lift-off cg")
    p.add_argument("--openrocket-compatible", action="store_true",
                   help="OpenRocket's fin formula, interference factor and body lift")
    p.add_argument("--power-on", action="store_true",
                   help="drag with the motor burning (the jet fills part of the base)")
    p.add_argument("--configuration", type=int, default=1,
                   help="of a multi-stage vehicle: 1 the whole stack (default), 2 without the "
                        "bottom stage, ...")
    p.add_argument("--motor-dir", type=Path, action="append", default=[],
                   help="folder of .eng motor files for an .ork design")
    p.add_argument("--format", choices=("json", "csv"), default="json")
    p.set_defaults(func=_cmd_coefficients)

    p = sub.add_parser("fly", parents=[common],
                       help="fly the vehicle (rail to apogee) and print the flight's summary")
    p.add_argument("vehicle", type=Path, help="vehicle file (.yaml) or OpenRocket design (.ork)")
    p.add_argument("--no-wind", action="store_true", help="fly in still air")
    p.add_argument("--csv", type=Path, default=None, help="also write the trajectory to CSV")
    p.add_argument("--motor-dir", type=Path, action="append", default=[],
                   help="folder of .eng motor files for an .ork design")
    p.add_argument("--format", choices=("text", "json"), default="json")
    p.set_defaults(func=_cmd_fly)

    p = sub.add_parser("import", parents=[common],
                       help="import an OpenRocket design (.ork) into an aerorep vehicle file")
    p.add_argument("design", type=Path, help="OpenRocket file (.ork, zipped or plain XML)")
    p.add_argument("-o", "--output", type=Path, default=None,
                   help="vehicle file to write (default: print it)")
    p.add_argument("--motor-dir", type=Path, action="append", default=[],
                   help="folder of .eng motor files to match the design's motor (repeatable)")
    p.add_argument("--force", action="store_true", help="replace an existing output file")
    p.set_defaults(func=_cmd_import)

    p = sub.add_parser("study", parents=[common], help="design studies")
    study = p.add_subparsers(dest="study", required=True, metavar="STUDY")
    p = study.add_parser("drag-loss", parents=[common],
                         help="culmination altitude against thrust-to-weight psi0 for a grid "
                              "of drag parameters K (14.4, Fig. 14.8)")
    p.add_argument("vehicle", type=Path, help="vehicle file (.yaml) or OpenRocket design (.ork)")
    p.add_argument("--psi0", default="1.5:10:40", help="start:stop:count of psi0 [-]")
    p.add_argument("--K", default="0:30:8", help="start:stop:count of K [m^2/MN]")
    p.add_argument("--motor-dir", type=Path, action="append", default=[],
                   help="folder of .eng motor files for an .ork design")
    p.add_argument("--format", choices=("text", "json"), default="text")
    p.set_defaults(func=_cmd_study)

    p = sub.add_parser("motor", parents=[common],
                       help="read a RASP .eng or RockSim .rse motor file and print its figures")
    p.add_argument("file", type=Path)
    p.add_argument("--designation", default=None, help="motor to take from a file of several")
    p.add_argument("--format", choices=("text", "json"), default="text")
    p.set_defaults(func=_cmd_motor)

    p = sub.add_parser("atmosphere", parents=[common],
                       help="U.S. Standard Atmosphere 1976 at given altitudes")
    p.add_argument("altitude", type=float, nargs="+", help="geometric altitudes [m]")
    p.add_argument("--format", choices=("text", "json"), default="text")
    p.set_defaults(func=_cmd_atmosphere)

    from aerorep.diff import add_diff_parser
    from aerorep.studies.cli_studies import add_dispersion_parser, add_sweep_parser
    from aerorep.validation.command import add_validate_parser

    add_dispersion_parser(sub, common)
    add_sweep_parser(sub, common)

    add_validate_parser(sub, common)  # exit code 1 when a validation case fails
    add_diff_parser(sub, common)
    return parser


def _check_source_date_epoch() -> str | None:
    """A problem with SOURCE_DATE_EPOCH (which pins the report date), or None."""
    import os

    value = os.environ.get("SOURCE_DATE_EPOCH")
    if value is None:
        return None
    if not value.strip().isdigit() or int(value) > 253_402_300_799:  # up to year 9999
        return (f"SOURCE_DATE_EPOCH must be a whole number of seconds since 1970-01-01 UTC, "
                f"got {value[:40]!r}; unset it or fix it")
    return None


class _Terminated(BaseException):
    """SIGTERM, raised where the program is, so that cleanups run."""


def _terminated(signum, frame):
    raise _Terminated


def main(argv: list[str] | None = None) -> int:
    from aerorep.errors import AerorepError

    parser = build_parser()
    args = parser.parse_args(_join_negative_lists(sys.argv[1:] if argv is None else list(argv)))
    problem = _check_source_date_epoch()
    if problem:  # checked before numpy is imported: numpy's f2py reads it too, and crashes
        print(f"aerorep: error: {problem}", file=sys.stderr)
        return EXIT_BAD_INPUT
    # SIGTERM (a CI timeout, kill) unwinds like Ctrl-C: the workers are stopped and the
    # half-written temporary report folder is removed
    with contextlib.suppress(ValueError):  # not the main thread: leave the handler alone
        signal.signal(signal.SIGTERM, _terminated)
    try:
        return args.func(args)
    except AerorepError as exc:
        print(f"aerorep: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("aerorep: interrupted", file=sys.stderr)
        return 130
    except _Terminated:
        print("aerorep: terminated", file=sys.stderr)
        return 143
    except BrokenPipeError:
        # the reader of the output went away (| head): stop quietly, as other tools do
        with contextlib.suppress(OSError):
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    except OSError as exc:
        # the file system refused a path given on the command line (an output folder that
        # is a file, a missing parent folder) or a scheduler's address is not reachable;
        # any other OSError (a missing template, a full disk) is reported as below
        problem = None if args.debug else _argument_os_error(args, exc)
        if problem is None:
            return _internal_error(args, exc)
        print(f"aerorep: error: {problem}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except Exception as exc:  # a bug: say so plainly, traceback only on request
        return _internal_error(args, exc)


def _internal_error(args, exc: BaseException) -> int:
    if args.debug:
        raise exc
    print(f"aerorep: internal error: {type(exc).__name__}: {exc}\n"
          "This is a bug in aerorep; run again with --debug for the traceback and report it "
          "with the input file.", file=sys.stderr)
    return EXIT_INTERNAL


def _argument_os_error(args, exc: OSError) -> str | None:
    """The message for an OSError caused by a path or address given on the command line,
    None for any other."""
    import errno

    names = [str(n) for n in (exc.filename, getattr(exc, "filename2", None)) if n]
    what = exc.strerror or str(exc)
    scheduler = getattr(args, "scheduler", None)
    if scheduler and scheduler != "local" and not names and scheduler in str(exc):
        return f"{what} (expected a reachable Dask scheduler address for --scheduler)"
    given = [str(v) for v in vars(args).values()
             if (isinstance(v, Path) or (isinstance(v, str) and os.sep in v))
             and str(v) != scheduler]
    if exc.errno in (errno.ENOSPC, getattr(errno, "EDQUOT", errno.ENOSPC), errno.EROFS):
        # the machine, not the input: a full disk or a read-only file system
        where = f"{names[0]}: " if names else ""
        return f"{where}{what} while writing the outputs (expected room to write them)"
    if not names:  # pandas names the folder in its text only
        for arg in given:
            parent = str(Path(arg).parent)
            if arg in what or (parent not in (".", os.sep) and parent in what):
                return f"{what} (expected a path given on the command line that can be written)"
    for name in names:
        for arg in given:
            resolved = str(Path(arg).expanduser().resolve())
            sibling = Path(name).parent.resolve() == Path(resolved).parent and \
                Path(name).name.startswith("." + Path(arg).name)  # its temporary file
            if name in (arg, resolved) or name.startswith(resolved + os.sep) or \
                    name.startswith(arg.rstrip(os.sep) + os.sep) or sibling or \
                    resolved.startswith(str(Path(name).resolve()) + os.sep):
                return (f"{name}: {what} (expected a path given on the command line that "
                        "can be written)")
    if scheduler and scheduler != "local" and not names:
        return f"{what} (expected a reachable Dask scheduler address for --scheduler)"
    return None


if __name__ == "__main__":
    sys.exit(main())
