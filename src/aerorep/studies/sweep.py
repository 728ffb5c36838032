"""Design-space sweeps: static margin, apogee, damping and drag over a grid of design values.

``run_sweep(vehicle, ["fins[0].span=0.08:0.14:7", "mass.dry_mass=8:11:4"])`` builds
every variant of the grid with :func:`dataclasses.replace`, each checked first against
the vehicle file's rules (:func:`apply_values`), before flying any, and computes, per
point:

* ``static_margin_min_cal``: the lowest (x_np - x_cg)/d from rail exit to apogee;
* ``apogee_m``, ``rail_exit_speed_m_s``, ``max_dynamic_pressure_pa``;
* ``damping_ratio_min``: the lowest short-period damping ratio (14.3-8) of the flight;
* ``static_margin_min_judged_cal``, ``damping_ratio_min_judged``: the same over the
  dense-air flight the requirements judge (:func:`aerorep.flight.batch.judged_columns`);
* ``CD0_design``: the zero-lift drag coefficient at the design Mach number;
* ``static_margin_design_liftoff_cal``: the margin at the design Mach, lift-off cg.

One nominal flight of :func:`aerorep.flight.batch.fly_batch` per point (to apogee), on
the coefficient table of :func:`aerorep.studies.dispersion.prepare_dispersion`.

Key paths are those of the vehicle file (:data:`SWEEP_KEYS`); values are in its SI
units, or with units ("80 mm:140 mm:7").
"""

from __future__ import annotations

import copy
import dataclasses
import itertools
import math
import re
from pathlib import Path

import numpy as np
import pandas as pd

from aerorep.errors import InputError
from aerorep.vehicle.model import Vehicle

__all__ = ["SWEEP_KEYS", "apply_value", "apply_values", "parse_vary", "run_sweep"]

#: Sweepable keys -> kind of quantity. ``fins[i].<field>`` for any fin set i.
FIN_FIELDS = {"span": "length", "root_chord": "length", "tip_chord": "length",
              "sweep": "length", "leading_edge": "length", "thickness": "length",
              "cant": "angle"}
SWEEP_KEYS = {
    "mass.dry_mass": "mass", "mass.dry_cg": "length", "mass.dry_pitch_inertia": "inertia",
    "launch.rail_length": "length", "launch.elevation": "angle",
    "motor.propellant_cg": "length", "motor.nozzle_exit": "length",
    "motor.thrust_misalignment": "angle", "surface_roughness": "length",
    **{f"fins[i].{name}": kind for name, kind in FIN_FIELDS.items()},
}
_FIN_KEY = re.compile(r"fins\[(\d+)\]\.(\w+)$")
#: Most grid points of one sweep.
MAX_POINTS = 10_000


def _kind(key: str) -> str:
    m = _FIN_KEY.match(key)
    generic = f"fins[i].{m.group(2)}" if m else key
    if generic not in SWEEP_KEYS:
        raise InputError(f"cannot sweep '{key}'", key="--vary",
                         expected="one of " + ", ".join(SWEEP_KEYS))
    return SWEEP_KEYS[generic]


def parse_vary(text: str) -> tuple[str, np.ndarray]:
    """``"fins[0].span=0.08:0.14:7"`` -> (key, values [SI]): start:stop:count, linear."""
    from aerorep.io.units import to_si

    if "=" not in text:
        raise InputError(f"--vary {text!r} has no '='", key="--vary",
                         expected="KEY=start:stop:count, e.g. fins[0].span=0.08:0.14:7")
    key, spec = (part.strip() for part in text.split("=", 1))
    kind = _kind(key)
    parts = spec.split(":")
    if len(parts) != 3:
        raise InputError(f"--vary {text!r}: the range must be start:stop:count", key="--vary",
                         expected="e.g. 0.08:0.14:7 or '80 mm:140 mm:7'")
    try:
        count = int(parts[2])
    except ValueError:
        raise InputError(f"--vary {text!r}: the count {parts[2]!r} is not a whole number",
                         key="--vary") from None
    if not 1 <= count <= 1000:
        raise InputError(f"--vary {text!r}: the count must be from 1 to 1000", key="--vary")
    start, stop = (to_si(p.strip(), kind, key=key) for p in parts[:2])
    return key, np.linspace(start, stop, count)


def apply_value(vehicle: Vehicle, key: str, value: float) -> Vehicle:
    """The variant of ``vehicle`` with the key path ``key`` set to ``value`` [SI]
    (:func:`apply_values` with one key)."""
    return apply_values(vehicle, {key: value})


def apply_values(vehicle: Vehicle, values: dict[str, float]) -> Vehicle:
    """The variant of ``vehicle`` with each key path of ``values`` set [SI].

    Built with :func:`dataclasses.replace` (derived values such as a fin's body radius
    follow). For a vehicle read from a single-vehicle file that is unchanged since, the
    values are first set in the file's data and read through its rules
    (:func:`aerorep.io.vehicle_yaml.vehicle_from_data`): a variant the file would refuse
    (a cant beyond 15 deg, a fin past the aft end, a dry mass below the motor case) raises
    InputError naming the file, the key and the value.
    """
    values = {k: float(v) for k, v in values.items()}
    _check_against_the_file(vehicle, values)
    for key, value in values.items():
        vehicle = _replaced(vehicle, key, value)
    return vehicle


def _check_against_the_file(vehicle: Vehicle, values: dict[str, float]) -> None:
    from aerorep.io.vehicle_yaml import vehicle_from_data
    from aerorep.io.yaml_source import read_yaml

    source = Path(vehicle.source_file) if vehicle.source_file else None
    if source is None or not source.is_file():
        return
    data, lines, text, digest = read_yaml(source)
    if digest != vehicle.source_sha256 or not isinstance(data, dict) or "stages" in data:
        return  # edited since, or a stages file: nothing to check against
    data = copy.deepcopy(data)
    for key, value in values.items():
        m = _FIN_KEY.match(key)
        if m:
            i, name = int(m.group(1)), m.group(2)
            fins = data.get("fins") or []
            if i >= len(fins) or i >= len(vehicle.fins):
                raise InputError(f"the vehicle has {len(vehicle.fins)} fin sets, no fins[{i}]",
                                 file=source, key="--vary")
            if "sweep_angle" in fins[i]:  # the variant keeps the sweep length, not the angle
                fins[i].pop("sweep_angle")
                fins[i]["sweep"] = vehicle.fins[i].sweep
            fins[i][name] = value
        else:
            section, _, name = key.partition(".")
            if name:
                data.setdefault(section, {})[name] = value
            else:
                data[section] = value
    try:
        vehicle_from_data(source, data, lines, text, digest)
    except InputError as exc:
        point = ", ".join(f"{k} = {v:.6g}" for k, v in values.items())
        raise InputError(f"{point} (SI units) makes a vehicle the file's rules refuse: "
                         f"{exc.key or ''}: {exc.problem}", file=source, key="--vary",
                         expected=exc.expected) from None


def _replaced(vehicle: Vehicle, key: str, value: float) -> Vehicle:
    """``apply_value`` for a vehicle built in Python: dataclasses.replace."""
    replace = dataclasses.replace
    value = float(value)
    m = _FIN_KEY.match(key)
    try:
        if m:
            i, name = int(m.group(1)), m.group(2)
            if i >= len(vehicle.fins):
                raise InputError(f"the vehicle has {len(vehicle.fins)} fin sets, no fins[{i}]",
                                 key=key)
            fins = list(vehicle.fins)
            fin = replace(fins[i], **{name: value})
            if name in ("leading_edge", "root_chord"):
                fin = replace(fin, body_radius=float(vehicle.body.radius_at(
                    fin.leading_edge + 0.5 * fin.root_chord)))
            if fin.leading_edge + fin.root_chord > vehicle.length * (1 + 1e-9):
                raise InputError(f"{key} = {value:g} puts the fin past the aft end", key=key)
            fins[i] = fin
            return replace(vehicle, fins=tuple(fins))
        section, _, name = key.partition(".")
        if section == "mass":
            field = {"dry_mass": "mass", "dry_cg": "cg", "dry_pitch_inertia": "pitch_inertia"}
            return replace(vehicle, dry=replace(vehicle.dry, **{field[name]: value}))
        if section == "launch":
            return replace(vehicle, launch=replace(vehicle.launch, **{name: value}))
        if section == "motor":
            return replace(vehicle, propulsion=replace(vehicle.propulsion, **{name: value}))
        if key == "surface_roughness":
            return replace(vehicle, surface_roughness=value)
    except InputError as exc:
        raise InputError(exc.problem, key=key, expected=exc.expected) from None
    raise InputError(f"cannot sweep '{key}'", key=key)  # pragma: no cover - _kind checked


def _point(vehicle: Vehicle) -> dict:
    """The figures of one grid point."""
    from aerorep.flight.batch import BatchCases, fly_batch
    from aerorep.performance import estimated_design_mach
    from aerorep.results import zero_lift_drag_function
    from aerorep.studies.dispersion import prepare_dispersion
    from aerorep.vehicle.mass import mass_properties

    tables = prepare_dispersion(vehicle)
    res = fly_batch(tables, BatchCases.nominal(vehicle, 1), descent="none")
    # as the report's design Mach: the file's, else the flight's highest (clipped 0.1 to 6)
    flown = float(res["max_mach"][0])
    design = vehicle.aerodynamics.design_mach or (
        round(min(6.0, max(0.1, flown)), 2) if math.isfinite(flown) and flown > 0.0
        else estimated_design_mach(vehicle))
    aero = tables.prepared.aero
    x_np = float(aero.x_np_array(design))
    cg0 = float(mass_properties(vehicle, np.array([0.0])).cg[0])
    return {
        "static_margin_min_cal": float(res["static_margin_min_cal"][0]),
        "static_margin_design_liftoff_cal": (x_np - cg0) / vehicle.reference_diameter,
        "apogee_m": float(res["apogee_m"][0]),
        "rail_exit_speed_m_s": float(res["rail_exit_speed_m_s"][0]),
        "max_dynamic_pressure_pa": float(res["max_dynamic_pressure_pa"][0]),
        "damping_ratio_min": float(res["damping_ratio_min"][0]),
        "static_margin_min_judged_cal": float(res["static_margin_min_judged_cal"][0]),
        "damping_ratio_min_judged": float(res["damping_ratio_min_judged"][0]),
        "design_mach": float(design),
        "CD0_design": float(np.asarray(zero_lift_drag_function(vehicle)(design))),
        "status": res.status[0],
    }


def run_sweep(vehicle: Vehicle, varies: list[str], *, scheduler=None,
              progress=None) -> pd.DataFrame:
    """The design-space table over the full grid of ``varies`` (module notes).

    Parameters
    ----------
    vehicle : Vehicle
    varies : list of str
        ``KEY=start:stop:count`` each; the grid is their outer product.
    scheduler : None, "local", "tcp://host:port" or dask.distributed.Client
        None computes in-process; else one Dask task per grid point.
    progress : callable, optional
        ``progress(done, total)``.

    Returns
    -------
    pandas.DataFrame
        One row per grid point: the swept keys, then the figures.
    """
    if not varies:
        raise InputError("nothing to sweep", key="--vary", expected="--vary KEY=a:b:n")
    axes = [parse_vary(v) for v in varies]
    keys = [k for k, _ in axes]
    if len(set(keys)) != len(keys):
        raise InputError("a key is swept twice", key="--vary")
    grid = list(itertools.product(*[vals for _, vals in axes]))
    if len(grid) > MAX_POINTS:
        raise InputError(f"the grid has {len(grid)} points, more than {MAX_POINTS}",
                         key="--vary")
    variants = [apply_values(vehicle, dict(zip(keys, point))) for point in grid]
    rows: list = [None] * len(grid)
    if scheduler is None:
        for k, v in enumerate(variants):
            rows[k] = _point(v)
            if progress is not None:
                progress(k + 1, len(grid))
    else:
        from dask.distributed import as_completed

        from aerorep.studies.dispersion import _client

        client, cluster, owned = _client(scheduler)
        try:
            futures = {client.submit(_point, v, pure=False): k for k, v in enumerate(variants)}
            for done, fut in enumerate(as_completed(futures), start=1):
                rows[futures[fut]] = fut.result()
                if progress is not None:
                    progress(done, len(grid))
        finally:
            if owned:
                client.close()
            if cluster is not None:
                cluster.close()
    frame = pd.DataFrame([dict(zip(keys, point)) for point in grid])
    return pd.concat([frame, pd.DataFrame(rows)], axis=1)
