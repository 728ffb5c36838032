"""Read and check a multi-stage vehicle file (``stages:``) into a :class:`~aerorep.vehicle.stack.Stack`.

A multi-stage file has a top-level ``stages:`` list *instead of* ``body``,
``fins``, ``mass`` and ``motor``; everything else (``name``, ``reference``,
``surface_roughness``, ``aerodynamics``, ``launch``, ``environment``,
``requirements``) is as in a single-stage file and applies to every
configuration. Stage 1 is the upper stage (nose first); each later item is the
stage below it. Every position (``dry_cg``, ``propellant_cg``, ``nozzle_exit``,
fins' ``leading_edge``) is measured from the nose tip of the whole stack and
must lie on the stage's own body::

    stages:
      - name: sustainer                    # optional, default "stage 1"
        body:                              # nose first
          - nose: {shape: haack, length: 0.40 m, diameter: 80 mm}
          - tube: {length: 1.2 m, diameter: 80 mm}
        fins: [...]                        # as in a single-stage file, x from the nose tip
        mass: {dry_mass: 3.1 kg, dry_cg: 0.85 m, dry_pitch_inertia: ..., dry_roll_inertia: ...}
        motor: {thrust_curve: motors/valkyrie.eng, propellant_cg: 1.35 m}
        ignition: {after_separation: 1 s}  # or {after_burnout_of_stage_below: 1.5 s}
      - name: booster                      # the stage below: its body continues aft
        body:
          - transition: {length: 0.06 m, aft_diameter: 102 mm}
          - tube: {length: 0.9 m, diameter: 102 mm}
        fins: [...]
        mass: {...}                        # the booster's own dry mass, motor case included
        motor: {thrust_curve: motors/astra.eng, propellant_cg: 2.1 m}
        ignition: {at: liftoff}            # the bottom stage; may be left out
        separation: {after_burnout: 0.2 s} # leaves the stage above 0.2 s after its burnout

The sections are read by the readers of :mod:`aerorep.io.vehicle_yaml`, so
every value is checked as in a single-stage file, and every error names the
file, the line and the key path (``stages[1].fins[0].span``).
"""

from __future__ import annotations

import re
from pathlib import Path

from aerorep.errors import InputError
from aerorep.io import vehicle_yaml as vy
from aerorep.io.yaml_source import Reader, describe, read_yaml
from aerorep.vehicle.geometry import Body
from aerorep.vehicle.stack import (
    Stack,
    Stage,
    StageEvent,
    build_configurations,
    stage_times,
)

__all__ = ["MAX_STAGES", "STACK_TOP_KEYS", "STAGE_KEYS", "is_multistage", "load_stack"]

#: Top-level keys of a multi-stage file.
STACK_TOP_KEYS = ("name", "description", "revision", "reference", "stages",
                  "surface_roughness", "aerodynamics", "launch", "environment",
                  "requirements")
#: Keys of one stage.
STAGE_KEYS = ("name", "body", "fins", "mass", "motor", "ignition", "separation")
#: Most stages accepted.
MAX_STAGES = 5
#: Longest event delay accepted [s].
MAX_DELAY = 600.0
#: Sections of a single-stage file that a ``stages:`` file gives per stage.
PER_STAGE = ("body", "fins", "mass", "motor")


# ---------------------------------------------------------------------------
# peeking
# ---------------------------------------------------------------------------
_STAGES_LINE = re.compile(r"^stages\s*:")
#: Bytes read by :func:`is_multistage` at most (a vehicle file is a few kB).
PEEK_BYTES = 1_000_000


def is_multistage(path: str | Path) -> bool:
    """True if the YAML file at ``path`` has a top-level ``stages:`` key.

    Cheap and safe: reads at most :data:`PEEK_BYTES` as text and looks for a line
    starting (in column 0) with ``stages:``, without parsing the YAML; a file that
    cannot be read gives False (the single-stage reader then reports why). A
    flow-style top level (``{name: x, stages: [...]}``) is not recognised.
    """
    try:
        with open(path, "rb") as handle:
            raw = handle.read(PEEK_BYTES)
    except OSError:
        return False
    text = raw.decode("utf-8", errors="replace")
    return any(_STAGES_LINE.match(line) for line in text.splitlines())


# ---------------------------------------------------------------------------
# readers that put the stage's key path in front of the section readers' paths
# ---------------------------------------------------------------------------
class _MappedReader(Reader):
    """A :class:`Reader` whose key paths (messages and line look-ups) go through
    ``translate``: the readers of :mod:`aerorep.io.vehicle_yaml` read ``("fins", 0)``
    and the error says ``stages[1].fins[0]`` with that line."""

    def __init__(self, base: Reader, translate):
        super().__init__(base.path, base.lines)
        self._translate = translate

    def key_path(self, path: tuple) -> str:  # instance method over the staticmethod
        return Reader.key_path(self._translate(tuple(path)))

    def line(self, path: tuple) -> int | None:
        return Reader.line(self, self._translate(tuple(path)))


def _prefixed(r: Reader, prefix: tuple) -> _MappedReader:
    return _MappedReader(r, lambda path: prefix + path)


def _body_reader(r: Reader, counts: list[int]) -> _MappedReader:
    """Reader for the stack's body read as one list: ``("body", i, ...)`` maps to
    ``("stages", k, "body", j, ...)``."""

    def translate(path: tuple) -> tuple:
        if len(path) >= 2 and path[0] == "body" and isinstance(path[1], int):
            i = path[1]
            for k, n in enumerate(counts):
                if i < n:
                    return ("stages", k, "body", i) + path[2:]
                i -= n
        return ("stages",) + path[1:] if path and path[0] == "body" else path

    return _MappedReader(r, translate)


# ---------------------------------------------------------------------------
# the file
# ---------------------------------------------------------------------------
def load_stack(path: str | Path) -> Stack:
    """Read, check and build the multi-stage vehicle described by a YAML file.

    Parameters
    ----------
    path : str or Path
        The vehicle file with a top-level ``stages:`` list (see the module notes).
        Relative paths inside it (motors) are relative to its folder.

    Returns
    -------
    Stack
        Its stages, event times and the configurations that fly (whole stack first).

    Raises
    ------
    InputError
        Anything wrong with the file, with file, line, key path and reason.
    """
    path = Path(path)
    data, lines, text, digest = read_yaml(path)
    r = Reader(path, lines)
    if isinstance(data, dict) and "stages" not in data:
        raise r.error(("stages",), "is missing", "a list of stages, the upper stage first "
                                                 "(or a single-stage file: load_vehicle)")
    if isinstance(data, dict):
        for key in PER_STAGE:
            if key in data:
                raise r.error((key,), f"'{key}' cannot be given beside 'stages': each stage "
                                      f"has its own", f"'{key}' inside each item of stages")
        if "drag" in data:
            raise r.error(("drag",), "a drag override is not supported in a multi-stage file",
                          "no 'drag' key: each configuration's drag is built up")
    top = r.mapping(data, (), STACK_TOP_KEYS, "vehicle sections")
    name = r.text(top, "name", ())
    if not name.strip():
        raise r.error(("name",), "is empty", "the vehicle's name, e.g. 'Kestrel HPR'")
    items = r.sequence(top["stages"], ("stages",), "stages, the upper stage first", MAX_STAGES)
    if not items:
        raise r.error(("stages",), "is empty", "a list of stages, the upper stage first")
    specs = [r.mapping(item, ("stages", k), STAGE_KEYS, "stage values")
             for k, item in enumerate(items)]

    # -- the body, read as one list so the parts join across the stages ---------------
    counts = []
    combined = []
    for k, spec in enumerate(specs):
        bpath = ("stages", k, "body")
        if "body" not in spec:
            raise r.error(bpath, "is missing", "a list of body parts" +
                          (", nose first" if k == 0 else " continuing aft of the stage above"))
        parts = r.sequence(spec["body"], bpath, "body parts (nose, tube, transition)",
                           vy.MAX_BODY_PARTS)
        if not parts:
            raise r.error(bpath, "is empty", "a list of body parts")
        if k > 0:
            for j, part in enumerate(parts):
                if isinstance(part, dict) and "nose" in part:
                    raise r.error(bpath + (j, "nose"), "only stage 1 (the upper stage) has a "
                                                       "nose", "a lower stage's body continues "
                                                               "the stage above: tubes and "
                                                               "transitions")
        counts.append(len(parts))
        combined.extend(parts)
    if len(combined) > vy.MAX_BODY_PARTS:
        raise r.error(("stages",), f"has {len(combined)} body parts in all, more than the "
                                   f"{vy.MAX_BODY_PARTS} accepted")
    full = vy._body(_body_reader(r, counts), {"body": combined})

    # -- each stage's sections, on the body of the stack down to it --------------------
    stages = []
    start = 0
    n = len(specs)
    for k, spec in enumerate(specs):
        sr = _prefixed(r, ("stages", k))
        parts = full.parts[start:start + counts[k]]
        start += counts[k]
        body = Body(parts=full.parts[:start])
        x_fore, x_aft = parts[0].x_fore, parts[-1].x_aft
        stage_name = r.text(spec, "name", ("stages", k), required=False) or f"stage {k + 1}"
        if stage_name in [st.name for st in stages]:
            raise r.error(("stages", k, "name"), f"'{stage_name}' names an earlier stage too",
                          "a name of its own for each stage (the report and summary.json "
                          "tell the stages apart by it)")
        fins = vy._fins(sr, spec, body)
        for i, fin in enumerate(fins):
            if fin.leading_edge < x_fore - 1e-9 * body.length:
                raise sr.error(("fins", i, "leading_edge"),
                               f"is at {fin.leading_edge:.6g} m, ahead of the stage, which "
                               f"starts at {x_fore:.6g} m from the nose tip",
                               f"a leading edge on the stage's own body, {x_fore:.6g} to "
                               f"{x_aft:.6g} m (positions are from the nose tip of the stack)")
        dry = vy._dry_mass(sr, spec, body)
        _check_on_stage(sr, ("mass", "dry_cg"), dry.cg, x_fore, x_aft)
        propulsion = vy._propulsion(sr, spec, body)
        vy.check_dry_mass_holds_the_case(sr, dry, propulsion)
        vy.check_inertia_bounds(sr, dry, body)
        _check_on_stage(sr, ("motor", "propellant_cg"), propulsion.propellant_cg, x_fore, x_aft)
        if propulsion.nozzle_exit < x_fore:
            raise sr.error(("motor", "nozzle_exit"), f"is at {propulsion.nozzle_exit:.6g} m, "
                                                     f"ahead of the stage ({x_fore:.6g} m)",
                           "a nozzle exit at or near the stage's aft end")
        ignition, separation = _events(sr, spec, k, n)
        stages.append(Stage(index=k, name=stage_name, parts=parts, fins=fins, dry=dry,
                            propulsion=propulsion, ignition=ignition, separation=separation))
    try:
        times = stage_times(stages)
    except InputError as exc:
        k = int(re.search(r"\[(\d+)\]", exc.key).group(1))
        key = specs[k]["ignition"] and next(iter(specs[k]["ignition"]))
        raise r.error(("stages", k, "ignition", key), exc.problem, exc.expected) from None

    ref = r.optional_mapping(top.get("reference"), ("reference",), ("diameter",),
                             "reference values")
    reference_diameter = r.quantity(ref, "diameter", ("reference",), "length", required=False,
                                    **vy.DIMENSION)
    roughness = r.quantity(top, "surface_roughness", (), "length", required=False,
                           default=vy.DEFAULT_ROUGHNESS, minimum=0.0, maximum=0.01,
                           limit_text="a roughness from 0 to 10 mm, e.g. 20 um")
    description = r.text(top, "description", (), required=False, max_length=2000)
    revision = r.text(top, "revision", (), required=False)
    configurations = build_configurations(
        stages, name=name, reference_diameter=reference_diameter,
        surface_roughness=roughness, launch=vy._launch(r, top),
        environment=vy._environment(r, top), requirements=vy._requirements(r, top),
        aerodynamics=vy._aerodynamics(r, top), description=description, revision=revision,
        source_file=str(path), source_sha256=digest, source_text=text)
    return Stack(name=name, stages=tuple(stages), configurations=configurations, times=times,
                 description=description, revision=revision, source_file=str(path),
                 source_sha256=digest, source_text=text)


def _check_on_stage(r: Reader, path: tuple, x: float, x_fore: float, x_aft: float) -> None:
    scale = 1e-9 * max(x_aft, 1.0)
    if not x_fore - scale <= x <= x_aft + scale:
        raise r.error(path, f"is at {x:.6g} m from the nose tip of the stack, outside this "
                            f"stage ({x_fore:.6g} to {x_aft:.6g} m)",
                      "a position on the stage's own body, measured from the nose tip of the "
                      "whole stack")


def _delay(r: Reader, spec: dict, key: str, path: tuple) -> float:
    return r.quantity(spec, key, path, "time", minimum=0.0, maximum=MAX_DELAY,
                      limit_text=f"a delay from 0 to {MAX_DELAY:g} s, e.g. '0.5 s'")


def _events(r: Reader, spec: dict, k: int, n: int) -> tuple[StageEvent, StageEvent | None]:
    """The ignition and separation rules of stage ``k`` of ``n`` (see the module notes)."""
    bottom = k == n - 1
    ipath = ("ignition",)
    if spec.get("ignition") is None:
        if not bottom:
            raise r.error(ipath, "is missing: an upper stage needs its ignition event",
                          "{after_separation: 0.5 s} or {after_burnout_of_stage_below: 1 s}")
        ignition = StageEvent(kind="liftoff")
    else:
        keys = ("at", "after_separation", "after_burnout_of_stage_below")
        ispec = r.mapping(spec["ignition"], ipath, keys, "the ignition event")
        if len(ispec) != 1:
            raise r.error(ipath, f"needs exactly one of {', '.join(keys)}, got {len(ispec)}",
                          "{at: liftoff} for the bottom stage, {after_separation: 0.5 s} "
                          "above it")
        (key, value), = ispec.items()
        if bottom:
            if key != "at" or value != "liftoff":
                raise r.error(ipath + (key,), "the bottom stage ignites at lift-off"
                              + ("" if key != "at" else f", got {describe(value)}"),
                              "{at: liftoff}, or leave ignition out")
            ignition = StageEvent(kind="liftoff")
        elif key == "at":
            raise r.error(ipath + ("at",), "only the bottom stage ignites at lift-off: an "
                                           "upper stage ignites after the stage below",
                          "{after_separation: 0.5 s} or {after_burnout_of_stage_below: 1 s}")
        else:
            ignition = StageEvent(kind=key, delay=_delay(r, ispec, key, ipath))
    spath = ("separation",)
    if k == 0:
        if spec.get("separation") is not None:
            raise r.error(spath, "stage 1 has no stage above it to separate from",
                          "separation on the lower stages only: each leaves the stage above")
        return ignition, None
    if spec.get("separation") is None:
        raise r.error(spath, "is missing: a lower stage needs its separation event",
                      "{after_burnout: 0.2 s}")
    sspec = r.mapping(spec["separation"], spath, ("after_burnout",), "the separation event")
    if "after_burnout" not in sspec:
        raise r.error(spath + ("after_burnout",), "is missing", "a delay such as 0.2 s")
    return ignition, StageEvent(kind="after_burnout",
                                delay=_delay(r, sspec, "after_burnout", spath))
