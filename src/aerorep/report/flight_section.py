"""Report sections "Flight", "Static stability", "Dynamic stability", "Roll" and "Wind".

Only formatting: every number comes from :class:`aerorep.results.Results`
(the flight, :mod:`aerorep.stability.along_flight`). Angles in degrees, altitudes
in m or km, on the way out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from aerorep.report import figures
from aerorep.report.context_types import FigureData, Row, Table, fmt
from aerorep.results import Results
from aerorep.review import stability_window_end
from aerorep.validation import status as validation_status

EVENT_LABELS = {"rail_exit": "rail exit", "burnout": "burnout", "max_q": "max dynamic pressure",
                "max_mach": "max Mach", "apogee": "apogee",
                "tumble": "tumbles (angle of attack past 90°): flight ends"}


def _nan_to_none(value):
    if value is None:
        return None
    value = float(value)
    return value if math.isfinite(value) else None


# ------------------------------------------------------------------------------- summary
def flight_summary(results: Results) -> dict:
    """The flight and stability keys of summary.json (SI; the unit in the key)."""
    flight = results.flight
    if flight is None:
        return {}
    s = flight.summary()
    out = {key: _nan_to_none(s[key]) for key in (
        "apogee_m", "max_mach", "max_speed_m_s", "rail_exit_speed_m_s", "burnout_time_s",
        "time_to_apogee_s", "max_dynamic_pressure_pa", "max_q_alpha_pa_rad",
        "apogee_downrange_m")}
    out["flight_status"] = flight.status
    window = stability_window(flight, results.vehicle.requirements.stability_q_fraction)
    out["stability_window_end_s"] = None if window is None else _nan_to_none(window.end)
    allowed = margin_with_cp_error(flight, results.coefficients.method_set)
    out[CP_ERROR_KEY] = None if allowed is None else _nan_to_none(allowed.lowest)
    out["static_margin_cal"] = {
        "rail_exit": _nan_to_none(s["static_margin_rail_exit_cal"]),
        "burnout": _nan_to_none(s["static_margin_burnout_cal"]),
        "max_mach": _nan_to_none(flight.events.get("max_mach", {}).get("static_margin_cal")),
        "min": _nan_to_none(s["static_margin_min_cal"]),
        "max": _nan_to_none(s["static_margin_max_cal"]),
    }
    stability = results.stability
    if stability is not None:
        out["short_period"] = {
            name: {key: _nan_to_none(value) for key, value in point.items()}
            for name, point in stability.points.items()}
        out["short_period"]["model"] = ("(14.3-8) with c1, c2 of (14.3-9); "
                                        "*_with_normal_force: with the Z_alpha term")
        out["damping_ratio_min"] = _nan_to_none(stability.minimum_damping_ratio())
        out["roll_resonance"] = [{k: (v if isinstance(v, str) else _nan_to_none(v))
                                  for k, v in c.items() if k != "index"}
                                 for c in stability.roll_resonance]
    check = results.nonlinear_check
    if check is not None:
        out["short_period_nonlinear_check"] = {
            "time_s": check.time_s, "natural_frequency_rad_s": check.natural_frequency_rad_s,
            "damping_ratio": float(check.damping_ratio),
            "linear_time_s": check.linear_time_s,
            "linear_natural_frequency_rad_s": check.linear_natural_frequency_rad_s,
            "linear_damping_ratio": check.linear_damping_ratio}
    if results.flight_head_wind is not None and results.flight_calm is not None:
        out["weathercocking_deg"] = _nan_to_none(weathercock_angle(results))
    return out


@dataclass(frozen=True)
class StabilityWindow:
    """Where the stability limits are judged: from rail exit to ``end`` [s], the last
    time the dynamic pressure is at least ``fraction`` of its maximum ``q_max`` [Pa]
    (:func:`aerorep.review.stability_window_end`)."""

    fraction: float
    q_max: float
    end: float

    def words(self) -> str:
        if self.fraction <= 0.0:
            return "judged from rail exit to the end of the flight"
        return (f"judged from rail exit to t = {self.end:.3g} s, the last time q̄ is at least "
                f"{100 * self.fraction:.3g} % of its {self.q_max / 1e3:.3g} kPa maximum")


def stability_window(flight, fraction: float) -> StabilityWindow | None:
    """The :class:`StabilityWindow` of ``flight`` (its samples off the rail), None if it
    has none."""
    f = flight.frame
    free = f[f["phase"] != "rail"]
    if not len(free):
        return None
    q = free["dynamic_pressure"].to_numpy()
    return StabilityWindow(float(fraction), float(np.nanmax(q)),
                           stability_window_end(free["time"].to_numpy(), q, fraction))


def _extreme_in_window(frame, column: str, end: float, sense: str):
    """(value, time, Mach) of the lowest (``sense`` "min") or highest ``column`` of the
    free-flight samples up to ``end``; None if there are none."""
    free = frame[(frame["phase"] != "rail") & (frame["time"] <= end)]
    values = free[column].to_numpy(dtype=float)
    if not np.any(np.isfinite(values)):
        return None
    i = int(np.nanargmin(values) if sense == "min" else np.nanargmax(values))
    return float(values[i]), float(free["time"].iloc[i]), float(free["mach"].iloc[i])


def requirement_figures(results: Results) -> tuple[dict, dict]:
    """The figures :func:`aerorep.review.evaluate_requirements` judges, and the words of
    where each stability figure was judged and found (its ``where``)."""
    flight = results.flight
    if flight is None:
        return {}, {}
    s = flight.summary()
    figures_ = {
        "rail_exit_speed": s["rail_exit_speed_m_s"],
        "max_dynamic_pressure": s["max_dynamic_pressure_pa"],
        "max_q_alpha": s["max_q_alpha_pa_rad"],
    }
    where: dict = {}
    window = stability_window(flight, results.vehicle.requirements.stability_q_fraction)
    if window is None:
        return figures_, where
    free = flight.frame[flight.frame["phase"] != "rail"]
    for key, sense in (("static_margin_min", "min"), ("static_margin_max", "max")):
        found = _extreme_in_window(flight.frame, "static_margin", window.end, sense)
        if found is not None:
            figures_[key] = found[0]
            where[key] = (f"{window.words()}; found at t = {found[1]:.3g} s, M {found[2]:.2g}"
                          + window_edge_words(free["time"], free["static_margin"], found[1],
                                              window.end, sense, "the margin"))
    lowest = lowest_damping_in_window(results.stability, window.end)
    if lowest is not None:
        zeta, t_z = lowest
        mach = float(np.interp(t_z, flight.frame["time"], flight.frame["mach"]))
        figures_["damping_ratio_min"] = zeta
        history = results.stability.history
        where["damping_ratio_min"] = (
            f"{window.words()}; found at t = {t_z:.3g} s, M {mach:.2g}"
            + window_edge_words(history.time_s, history.damping_ratio, t_z, window.end, "min",
                                "ζ"))
    return figures_, where


def window_edge_words(time, values, t_found: float, end: float, sense: str,
                      what: str) -> str:
    """"; at the window's end: ζ falls further after it" when the extreme judged in the
    window is its last sample and the history goes further beyond it (the value is then
    the window's choice, not a turning point of the flight); "" otherwise."""
    t = np.asarray(time, dtype=float)
    v = np.asarray(values, dtype=float)
    inside, after = t <= end, (t > end) & np.isfinite(v)
    if not inside.any() or not after.any() or t_found < t[inside].max() - 1e-9:
        return ""
    at_end = float(v[inside][-1])
    beyond = float(v[after].min()) if sense == "min" else float(v[after].max())
    if (beyond < at_end) if sense == "min" else (beyond > at_end):
        verb = "falls" if sense == "min" else "rises"
        return f"; at the window's end: {what} {verb} further after it, to {beyond:.3g}"
    return ""


def lowest_damping_in_window(stability, end: float) -> tuple[float, float] | None:
    """(damping ratio, time [s]) of the lowest damping ratio of (14.3-8) in ``stability``'s
    history up to ``end`` [s]; None without a stability analysis or a finite value."""
    if stability is None:
        return None
    t = np.asarray(stability.history.time_s, dtype=float)
    z = np.asarray(stability.history.damping_ratio, dtype=float)
    inside = (t <= end) & np.isfinite(z)
    if not inside.any():
        return None
    i = int(np.flatnonzero(inside)[np.argmin(z[inside])])
    return float(z[i]), float(t[i])


def _end_of_powered_flight(results: Results) -> float:
    """The (last motor's) burnout of the flight [s]; the burn time if it has no such event."""
    events = results.flight.events if results.flight is not None else {}
    return float(events.get("burnout", {}).get("time_s", results.vehicle.motor.burn_time))


def _path_angles(results: Results, time: float) -> tuple[float, float]:
    """Flight-path angles [rad] of the still-air and the head-wind flights at ``time``."""
    return tuple(float(np.interp(time, f.frame["time"], f.frame["flight_path_angle"]))
                 for f in (results.flight_calm, results.flight_head_wind))


def weathercock_angle(results: Results, time: float | None = None) -> float:
    """How far the flight path turns into a head wind by ``time`` [deg] (default the end of
    the powered flight, the last burnout of a staged flight): the flight-path angle of the
    still-air flight minus that of the head-wind flight (> 0: into the wind)."""
    g_calm, g_head = _path_angles(results, _end_of_powered_flight(results)
                                  if time is None else time)
    return math.degrees(g_calm - g_head)


# ------------------------------------------------------------------------------- flight
def max_powered_alpha_deg(flight) -> float:
    """Largest |α| of ``flight`` before the coast [deg]."""
    f = flight.frame
    return float(np.degrees(np.abs(f["alpha"][f["phase"] != "coast"]).max()))


def _event_rows(flight, stage_names) -> list[tuple[str, dict]]:
    """(label, event row) of the events table: :data:`EVENT_LABELS` in their order for one
    stage; for a multi-stage flight (``stage_names``, stage 1 first) every event in time
    order, each stage's ignition, burnout and separation named ("stage 2 (booster)
    burnout") in place of the last motor's unnamed burnout."""
    if not stage_names:
        return [(label, flight.events[name]) for name, label in EVENT_LABELS.items()
                if name in flight.events]
    out = []
    for name, row in flight.events.items():
        head, _, what = name.partition("_")
        if head.startswith("stage") and head[5:].isdigit() and what:
            k = int(head[5:])
            stage = stage_names[k - 1] if k <= len(stage_names) else ""
            out.append((f"stage {k} ({stage}) {what}" if stage else f"stage {k} {what}", row))
        elif name in EVENT_LABELS and name != "burnout":
            out.append((EVENT_LABELS[name], row))
    return sorted(out, key=lambda item: item[1]["time_s"])


def staging_marks(flight, stage_names) -> list[tuple[str, float]]:
    """(label, time) of the burnouts and separations of a multi-stage flight, for the
    time-history figures ("burnout 2", "separation 2": the stage's number)."""
    marks = []
    for k in range(1, len(stage_names) + 1):
        for what in ("burnout", "separation"):
            row = flight.events.get(f"stage{k}_{what}")
            if row is not None:
                marks.append((f"{what} {k}", float(row["time_s"])))
    return marks


def flight_section(results: Results, stage_names=()) -> list:
    """Section "Flight"; ``stage_names`` (stage 1 first) for a multi-stage flight."""
    flight = results.flight
    items: list = []
    if flight is None:
        return [Row("Flight", "not simulated")]
    f = flight.frame
    s = flight.summary()
    if not flight.left_rail:
        return [Row("Flight", "THE VEHICLE NEVER LEAVES THE RAIL: the thrust does not "
                    "overcome the weight component along the rail",
                    note=f"status {flight.status}")]
    wind = results.vehicle.environment.wind
    rows = []
    for label, ev in _event_rows(flight, stage_names):
        rows.append((label, fmt(ev["time_s"], 4), fmt(ev["altitude_m"], 5),
                     fmt(ev["x_m"], 4, zero_below=1e-6),
                     fmt(ev["speed_m_s"], 4), fmt(ev["airspeed_m_s"], 4), fmt(ev["mach"], 3),
                     fmt(ev["dynamic_pressure_pa"] / 1e3, 4), fmt(ev["alpha_deg"], 3),
                     fmt(ev["static_margin_cal"], 3)))
    items.append(Table(
        "Events of the flight (altitude above the launch site; wind: the vehicle file's, its "
        "component in the launch plane; speed: relative to the ground frame, vertical "
        "component included; airspeed: through the air, from which Mach and q"
        + ("; static margin: of the configuration flying, in its calibres, at a separation "
           "that of the configuration that separates" if stage_names else "") + ")",
        ("event", "time [s]", "altitude [m]", "downrange [m]", "speed [m/s]",
         "airspeed [m/s]", "Mach",
         "q [kPa]", "α [deg]", "static margin [cal]"), tuple(rows)))
    key = [
        Row("Apogee", f"{fmt(s['apogee_m'], 5)} m above the site", note=f"at "
            f"{fmt(s['time_to_apogee_s'], 4)} s, {fmt(s['apogee_downrange_m'], 4)} m downrange"),
        Row("Maximum Mach number / speed", f"{fmt(s['max_mach'], 3)} / "
            f"{fmt(s['max_speed_m_s'], 4)} m/s"),
        Row("Rail-exit speed", f"{fmt(s['rail_exit_speed_m_s'], 4)} m/s",
            note=f"{results.vehicle.launch.rail_length:.3g} m rail: after travelling the rail "
                 "length, when the last rail contact leaves it"),
        Row("Maximum dynamic pressure", f"{fmt(s['max_dynamic_pressure_pa'] / 1e3, 4)} kPa",
            note=f"at {fmt(s['time_of_max_q_s'], 3)} s"),
        Row("Maximum q·α", f"{fmt(s['max_q_alpha_pa_rad'] / 1e3, 4)} kPa rad"),
    ]
    items.extend(key)
    if results.losses is not None:
        lb = results.losses
        items.append(Table(
            "Velocity budget of the burn (14.4): ideal Δv − gravity loss − drag loss = "
            "remainder; the residual (thrust off the velocity, integration) is shown",
            ("quantity", "value [m/s]"),
            (("ideal Δv = I_sp g0 ln(M0/M_bo)", fmt(lb.ideal_delta_v, 5)),
             ("gravity loss ∫ g sin γ dt", fmt(lb.gravity_loss, 4)),
             ("drag loss ∫ D/M dt", fmt(lb.drag_loss, 4)),
             ("remainder", fmt(lb.remainder, 5)),
             ("burnout speed (flight)", fmt(lb.burnout_speed, 5)),
             ("residual", fmt(lb.residual, 3)))))
    t = f["time"].to_numpy()
    burn = results.vehicle.motor.burn_time
    fig = figures.time_histories(t, [
        ("altitude [km]", f["altitude"].to_numpy() / 1e3),
        ("speed [m/s]", f["speed"].to_numpy()),
        ("Mach [-]", f["mach"].to_numpy()),
        ("q [kPa]", f["dynamic_pressure"].to_numpy() / 1e3),
        ("α [deg]", f["alpha_deg"].to_numpy()),
    ], burn_time=burn, marks=staging_marks(flight, stage_names) if stage_names else ())
    items.append(FigureData("flight-histories", "Altitude, speed, Mach number, dynamic "
                            "pressure and angle of attack from ignition to apogee.",
                            figures.to_svg(fig)))
    items.append(Row("Model", "planar rigid-body flight in the launch plane (x, z, u, w, θ, q; "
                     "chapter 14.1), thrust along the axis with its misalignment, mass "
                     "properties over the burn, jet damping, C_N(M, α) and cp from the build-up, "
                     "zero-lift axial force from the drag build-up at each Reynolds number "
                     "(power on while burning), U.S. Standard Atmosphere 1976, inverse-square "
                     "gravity, no rotation until the vehicle has travelled the rail length",
                     note=f"wind {wind.speed:.3g} m/s; its cross-wind component is not flown"
                     if wind.speed else "still air"))
    for warning in flight.warnings:
        items.append(Row("Warning", warning))
    descent = ("the descent and the impact point, since this flight ends at apogee (a "
               "dispersion: section in the vehicle file adds a section 'Dispersion' that flies "
               "every case to impact and draws the impact ellipses)"
               if results.vehicle.dispersion is None else
               "the descent and the impact point of this flight, which ends at apogee: the "
               "Dispersion section flies every dispersed case to impact")
    items.append(Row("Not evaluated here", f"{descent}; aerodynamic heating; structural "
                     "loads beyond q·α"))
    return items


# ------------------------------------------------------------------------------- static
def _free_flight(flight):
    f = flight.frame
    return f[(f["phase"] != "rail") & (f["airspeed"] > 1.0)].drop_duplicates("time")


#: summary.json key of the lowest static margin less the CP error found in validation.
CP_ERROR_KEY = "static_margin_min_less_validation_cp_error_cal"


@dataclass(frozen=True)
class MarginWithCpError:
    """The static margin along the flight less the CP error found in validation.

    ``bands``: :func:`aerorep.validation.status.cp_error_bands` of the vehicle's method
    set; ``lowest`` [calibres] the lowest of margin less error over the free flight (the
    samples of the flight summary's minimum margin, every sample off the rail), at
    ``time`` [s] and ``mach``. ``lowest`` is None if the flight has no such sample.
    """

    bands: tuple
    lowest: float | None
    time: float | None
    mach: float | None


def margin_with_cp_error(flight, method_set: str) -> MarginWithCpError | None:
    """:class:`MarginWithCpError` of ``flight`` (a flight or a stage's segment, with the
    frame's ``phase``, ``mach`` and ``static_margin``), or None without a free flight or
    when no wind-tunnel CP case runs ``method_set`` (or no status file ships)."""
    if flight is None:
        return None
    bands = validation_status.cp_error_bands(method_set=method_set)
    if not any(b.points for b in bands):
        return None
    f = flight.frame
    free = f[f["phase"] != "rail"]
    reduced = validation_status.margin_less_cp_error(
        free["mach"].to_numpy(), free["static_margin"].to_numpy(), bands)
    if not np.any(np.isfinite(reduced)):
        return MarginWithCpError(bands, None, None, None)
    i = int(np.nanargmin(reduced))
    return MarginWithCpError(bands, float(reduced[i]), float(free["time"].iloc[i]),
                             float(free["mach"].iloc[i]))


def _band_label(band) -> str:
    if band.name == "subsonic":
        return f"subsonic, M < {band.mach_high:g}"
    if band.name == "transonic":
        return f"transonic, M {band.mach_low:g} to {band.mach_high:g}"
    return f"supersonic, M > {band.mach_low:g}"


def _cp_validation_items(results: Results) -> list:
    allowed = margin_with_cp_error(results.flight, results.coefficients.method_set)
    method_set = results.coefficients.method_set
    if allowed is None:
        why = ("this installation ships no validation status file"
               if not validation_status.STATUS_FILE.is_file() else
               f"no wind-tunnel CP case is run with the {method_set} method set")
        return [Row("Centre of pressure against the wind tunnel", f"not evaluated: {why}")]
    rows = tuple((_band_label(b), ", ".join(f"{m:g}" for m in b.mach_of_data),
                  ", ".join(b.cases), str(b.points),
                  f"{b.error_min:+.2f} to {b.error_max:+.2f}", f"{b.aft_error:.2f}")
                 for b in allowed.bands if b.points)
    items: list = [Table(
        "aerorep's centre of pressure against the wind tunnel, by Mach band: prediction "
        f"minus measurement at α ≤ {validation_status.CP_MARGIN_ALPHA_MAX_DEG:g}° on the "
        f"validation cases run with the {method_set} method set (appendix 'Validation "
        "status'); positive is aft of the measured CP, where the margin is over-stated",
        ("Mach band", "data at Mach", "cases", "points", "CP error [calibres]",
         "margin over-stated by up to [calibres]"), rows)]
    value = ("—" if allowed.lowest is None else
             f"{allowed.lowest:.3g} calibres, at t = {allowed.time:.3g} s and M {allowed.mach:.2g}")
    items.append(Row(
        "Lowest margin less the CP error found in validation", value,
        note="at each time the margin less the largest aft CP error of its Mach band: the "
             "errors are in the validation models' calibres and are applied to this "
             "vehicle's; a Mach number between or beyond the test points takes the worst "
             "error of its band, a band without data takes nothing off. It shows how far "
             "the method has been wrong on other fin-bodies, for the review; it is not a "
             "correction of the margin"))
    return items


def static_section(results: Results, diameters: tuple[float, ...] | None = None) -> list:
    """The section; ``diameters``: the reference diameter [m] of each configuration of a
    multi-stage vehicle in flight order (its margin is in the calibres of the
    configuration flying), None for one vehicle."""
    flight = results.flight
    if flight is None or not flight.left_rail:
        return [Row("Static stability along the flight", "not evaluated: no free flight")]
    free = _free_flight(flight)
    s = flight.summary()
    if diameters is None:
        d_text = f"d = {results.vehicle.reference_diameter * 1e3:.4g} mm"
    else:
        d_text = ("d the reference diameter of the configuration flying ("
                  + ", ".join(f"{d * 1e3:.4g} mm for configuration {k + 1}"
                              for k, d in enumerate(diameters))
                  + "), so the figures' margin changes its calibre at each separation")
    items: list = [
        Row("Definition", "static margin = (x_np − x_cg)/d in calibres, positive when stable: "
            "the chapter's (14.3-3) condition C_mα < 0 with x_np the neutral point "
            "(cp at α → 0) of the build-up at the flight's Mach number and x_cg the "
            f"centre of mass at that time; {d_text}"),
    ]
    rows = (("rail exit", fmt(s["static_margin_rail_exit_cal"], 3)),
            ("burnout" if diameters is None else
             f"last burnout (configuration {len(diameters)})",
             fmt(s["static_margin_burnout_cal"], 3)),
            ("max Mach", fmt(flight.events.get("max_mach", {}).get("static_margin_cal"), 3)),
            ("minimum, rail exit to apogee", fmt(s["static_margin_min_cal"], 3)),
            ("maximum, rail exit to apogee", fmt(s["static_margin_max_cal"], 3)))
    items.append(Table("Static margin along the flight", ("when", "margin [calibres]"), rows))
    if diameters is None:
        window = stability_window(flight, results.vehicle.requirements.stability_q_fraction)
        items.extend(_margin_at_flown_alpha(free, results.vehicle.reference_diameter, window))
    items.extend(_cp_validation_items(results))
    t = free["time"].to_numpy()
    margin = free["static_margin"].to_numpy()
    req = results.vehicle.requirements
    limits = [(f"{words} {value:.3g}", value) for words, value in
              (("required minimum", req.static_margin_min),
               ("allowed maximum", req.static_margin_max)) if value is not None]
    window = stability_window(flight, req.stability_q_fraction)
    ends = ([("end of the judged window", window.end)]
            if window is not None and req.stability_q_fraction > 0 else [])
    fig = figures.xy_lines([
        ("time from ignition [s]", "static margin [calibres]", [("static margin", t, margin)],
         []),
        ("Mach number", "static margin [calibres]",
         [("static margin", free["mach"].to_numpy(), margin)], []),
    ], limits=limits, x_marks=[ends])
    items.append(FigureData("margin-time", "Static margin from rail exit to apogee against "
                            "time (left) and against Mach number (right): the cg moves forward "
                            "as the propellant burns, the neutral point moves with Mach"
                            + ("; grey: the requirement limits" if limits else "")
                            + ("; dotted: the end of the dense-air window the requirements "
                               "judge" if ends else "") + ".",
                            figures.to_svg(fig)))
    fig = figures.xy_lines([("time from ignition [s]", "position [m from nose tip]",
                             [("x_cg", t, free["cg"].to_numpy()),
                              ("x_np", t, free["x_np"].to_numpy())], [])], height=3.0)
    items.append(FigureData("cg-np-time", "Centre of mass and neutral point along the flight.",
                            figures.to_svg(fig)))
    low = s["static_margin_min_cal"]
    items.append(Row("Verdict", "statically stable from rail exit to apogee" if low > 0 else
                     f"STATICALLY UNSTABLE in flight: the margin falls to {low:.3g} calibres"))
    return items


#: Smallest |alpha| [deg] at which the cp of the flown angle of attack is read: below it
#: C_N -> 0 and x_cp = C_m/C_N is round-off, and the cp is the neutral point anyway.
FLOWN_CP_ALPHA_MIN_DEG = 0.5


def _margin_at_flown_alpha(free, diameter: float, window: StabilityWindow | None) -> list:
    """The margin from the cp at the angle of attack flown, (x_cp - x_cg)/d, over the
    dense-air flight the requirements judge (``window``), where |alpha| is at least
    FLOWN_CP_ALPHA_MIN_DEG: the body's cross-flow lift moves the cp with alpha (section
    'Normal force and centre of pressure'), so at rail exit in a wind it can differ from
    the margin of the neutral point. (Near apogee, out of the window, alpha is large and
    the moments vanish.)"""
    inside = free if window is None or window.fraction <= 0 else free[free["time"]
                                                                       <= window.end]
    at = inside[np.abs(inside["alpha_deg"]) >= FLOWN_CP_ALPHA_MIN_DEG]
    where = ("from rail exit to apogee" if window is None or window.fraction <= 0 else
             f"from rail exit to t = {window.end:.3g} s (the judged window)")
    if not len(at):
        return [Row("Margin from the cp at the flown α", "α stays below "
                    f"{FLOWN_CP_ALPHA_MIN_DEG:g}° {where}: the cp is the neutral point")]
    margin = (at["x_cp"] - at["cg"]).to_numpy() / diameter
    k = int(np.nanargmin(margin))
    row = at.iloc[k]
    return [Row("Margin from the cp at the flown α, lowest",
                f"{fmt(float(margin[k]), 3)} calibres at t = {fmt(float(row['time']), 3)} s, "
                f"α {fmt(float(row['alpha_deg']), 3)}°, M {fmt(float(row['mach']), 2)}",
                note=f"(x_cp − x_cg)/d with the cp of the flown angle of attack, {where}, "
                     f"where |α| ≥ {FLOWN_CP_ALPHA_MIN_DEG:g}°; the margin above and the "
                     "requirements use the neutral point (α → 0)")]


# ------------------------------------------------------------------------------- dynamic
def dynamic_section(results: Results) -> list:
    stability = results.stability
    if stability is None:
        return [Row("Dynamic stability", "not evaluated: no free flight")]
    from aerorep.stability.short_period import step_and_impulse

    h = stability.history
    items: list = [Row("Model", "short-period motion of (14.3-8): I α̈ + c1 α̇ + c2 α = 0 with "
                       "c1 = İ + ṁ (x_e − x_cg)² − (C_mq + C_mα̇) q̄ S d²/(2V) (aerodynamic, "
                       "jet damping, inertia change) and c2 = −C_mα q̄ S d (14.3-9); natural "
                       "frequency, damping ratio, time to half amplitude and period (14.3-10). "
                       "The chapter holds the flight path fixed; the second damping column adds "
                       "the normal force's flight-path term Z_α = (C_Nα q̄ S + F)/(m V) "
                       "(python-control state-space model of α and q).")]
    rows = []
    for name, point in stability.points.items():
        rows.append((EVENT_LABELS[name], fmt(point["time_s"], 3),
                     fmt(point["natural_frequency_rad_s"], 4), fmt(point["damping_ratio"], 3),
                     fmt(point["damping_ratio_with_normal_force"], 3),
                     fmt(point["time_to_half_s"], 3), fmt(point["period_s"], 3)))
    items.append(Table("Short-period mode at the flight points",
                       ("point", "time [s]", "ω_n [rad/s]", "ζ (14.3-8)", "ζ with Z_α",
                        "t½ [s]", "period [s]"), tuple(rows)))
    t = np.asarray(h.time_s)
    fig = figures.pole_map(np.asarray(h.pole_1_real_1_s), np.abs(np.asarray(h.pole_1_imag_rad_s)),
                           t, "short-period poles (14.3-8) over the flight")
    items.append(FigureData("poles", "Pole migration of the short-period mode from rail exit "
                            "to apogee (both poles of each sample), coloured by time; left of "
                            "the axis is stable.", figures.to_svg(fig)))
    zeta_min = results.vehicle.requirements.damping_ratio_min
    fig = figures.time_histories(t, [
        ("ω_n [rad/s]", np.asarray(h.natural_frequency_rad_s)),
        ("ζ [-]", np.asarray(h.damping_ratio)),
        ("trim α [deg]", np.degrees(np.asarray(h.trim_alpha_rad))),
    ], burn_time=results.vehicle.motor.burn_time,
        limits=None if zeta_min is None else {1: [(f"required minimum {zeta_min:.3g}",
                                                    zeta_min)]})
    items.append(FigureData("damping-time", "Natural frequency, damping ratio (14.3-8) and the "
                            "trim angle of attack from the thrust misalignment (14.3-7) along "
                            "the flight" + ("" if zeta_min is None else
                                            "; grey: the required minimum damping ratio")
                            + ".", figures.to_svg(fig)))
    if "max_q" in stability.points:
        t_q = stability.points["max_q"]["time_s"]
        system = h.system_at(t_q, flight_path_term=True)
        period = stability.points["max_q"]["period_s"]
        t_final = 5.0 * period if math.isfinite(period) else 2.0
        step, impulse = step_and_impulse(system, t_final)
        frame = results.flight.frame
        v_q = float(np.interp(t_q, frame["time"], frame["airspeed"]))
        # the model's alpha is the body's against the undisturbed path; the air meets it at
        # alpha + w_g / V, which a gust raises at once and the weathercocking returns to 0
        y_step = np.degrees(np.asarray(step.outputs)[0, 1, :] + 1.0 / v_q)
        y_imp = np.degrees(np.asarray(impulse.outputs)[0, 0, :])  # alpha to a moment impulse
        fig = figures.xy_lines([
            ("time after the step [s]", "α + w_g/V per m/s of gust [deg]",
             [("vertical gust step", np.asarray(step.time), y_step)], []),
            ("time after the impulse [s]", "α per N m s [deg]",
             [("moment impulse", np.asarray(impulse.time), y_imp)], []),
        ])
        from aerorep.stability.short_period import frequency_response

        wn_q = stability.points["max_q"]["natural_frequency_rad_s"]
        wn_q = wn_q if math.isfinite(wn_q) and wn_q > 0 else 10.0
        omega = np.logspace(np.log10(wn_q / 30.0), np.log10(wn_q * 30.0), 200)
        response = frequency_response(system, omega)
        data = np.asarray(response.frdata)  # (outputs, inputs, omega), complex
        magnitude = np.abs(data)
        air = np.abs(data[0, 1, :] + 1.0 / v_q)  # alpha + w_g / V per unit gust
        bode = figures.xy_lines([
            ("frequency [rad/s]", "|α + w_g/V| per m/s of gust [deg]",
             [("gust", omega, np.degrees(air))], []),
            ("frequency [rad/s]", "|α| per N m of moment [deg]",
             [("misalignment moment", omega, np.degrees(magnitude[0, 0, :]))], []),
        ], log=True)
        items.append(FigureData("bode", "Frequency response of the linear short-period model "
                                "at max q (python-control): the angle the air meets, α + w_g/V "
                                "(α of the body against the undisturbed flight path, w_g the "
                                "gust), per unit sinusoidal vertical gust (left), and α per unit "
                                "pitching moment (right); the peak sits at the natural "
                                "frequency, its height set by the damping.",
                                figures.to_svg(bode)))
        items.append(FigureData("responses", f"Linear short-period model at max q (t = "
                                f"{t_q:.3g} s, python-control): the angle the air meets, "
                                f"α + w_g/V, after a 1 m/s vertical gust step (left: "
                                f"{math.degrees(1.0 / v_q):.3g}° at once at V = {v_q:.4g} m/s, "
                                "then weathercocked back to 0), and α after a unit "
                                "pitching-moment impulse (right).", figures.to_svg(fig)))
    check = results.nonlinear_check
    if check is not None:
        items.append(Row(
            "Check against the non-linear flight",
            f"pitch-rate kick of {check.kick_rad_s:.3g} rad/s at t = {check.time_s:.4g} s"
            f"{_kick_words(results, check.time_s)}: fitted ω_n "
            f"{check.natural_frequency_rad_s:.4g} rad/s and ζ {check.damping_ratio:.3g} over "
            f"the fit window, against the linear model with Z_α at its middle, t = "
            f"{check.linear_time_s:.4g} s: {check.linear_natural_frequency_rad_s:.4g} rad/s "
            f"and {check.linear_damping_ratio:.3g}",
            note=f"differences {_pct(check.natural_frequency_rad_s, check.linear_natural_frequency_rad_s)}"
                 f" and {_pct(check.damping_ratio, check.linear_damping_ratio)}; the chapter's "
                 f"fixed-path ζ is {check.chapter_damping_ratio:.3g}"))
    zmin = stability.minimum_damping_ratio()
    items.append(Row("Lowest damping ratio (14.3-8), rail exit to apogee", fmt(zmin, 3),
                     note="" if results.vehicle.requirements.damping_ratio_min is None else
                     "the design-review check judges the dense-air flight only, section 1"))
    return items


def _kick_words(results: Results, t_kick: float) -> str:
    """Why the kick is where it is: at max q, or just after burnout when the motor would
    stop inside the fit window (:func:`aerorep.stability.along_flight.nonlinear_check`)."""
    events = results.flight.events
    t_q = events.get("max_q", {}).get("time_s")
    t_b = events.get("burnout", {}).get("time_s")
    if t_b is not None and t_q is not None and t_kick > t_q and abs(t_kick - t_b) < 0.1:
        return (" (just after burnout: the motor would stop inside the fit window after max "
                "q, and the linear model holds one flight phase)")
    return " (max q)"


def _pct(a: float, b: float) -> str:
    return f"{100.0 * (a / b - 1.0):+.2g} %" if b else "—"


# ------------------------------------------------------------------------------- roll
def roll_section(results: Results, key: str = "roll", start: str = "p = 0 at rail exit"
                 ) -> list:
    """Section "Roll" of ``results`` (anything with its ``vehicle`` and ``stability``);
    ``key`` names its figure (one per configuration of a multi-stage vehicle), ``start``
    says where its roll history begins."""
    stability = results.stability
    vehicle = results.vehicle
    cants = [math.degrees(f.cant) for f in vehicle.fins]
    if stability is None:
        return [Row("Roll", "not evaluated: no free flight")]
    samples = stability.samples
    p = samples["roll_rate_rad_s"].to_numpy()
    coefficients = getattr(results, "coefficients", None)
    openrocket = getattr(coefficients, "method_set", "aerorep") == "openrocket"
    method = ("strip theory on independent fin panels (Barrowman; the OpenRocket-compatible "
              "method set)" if openrocket else
              "strip theory on the fin panels (Barrowman) times slender-body theory's "
              "interference in roll up to Mach 1 (Adams & Dugan, NACA Report 1088: the body, "
              "the neighbouring panels, the antisymmetric load of a rolling fin set), "
              "kept faster than sound only on the strips inside the Mach cone of each "
              "root leading edge, the part of a panel that can feel the body and its "
              "neighbours")
    items: list = [Row("Fin cant", ", ".join(f"{c:.3g}°" for c in cants) or "no fins",
                       note="linear rolling (14.3.3) with the roll inertia: I_xx dp/dt = q̄ S d "
                            f"(C_lδ δ + C_lp p d/(2V)) from {start}, which follows "
                            "the steady rate −C_lδ δ 2V/(C_lp d) in dense air and keeps its "
                            "spin where the air is thin; C_lδ and C_lp from the build-up, by "
                            + method)]
    if not np.any(p != 0.0):
        items.append(Row("Roll resonance", "no fin cant: no steady roll forcing, no roll "
                         "resonance from it (misalignments and asymmetries are not modelled)"))
        return items
    t = samples["time_s"].to_numpy()
    steady = samples["steady_roll_rate_rad_s"].to_numpy()
    fig = figures.xy_lines([("time from ignition [s]", "frequency [rad/s]",
                             [("|p| roll rate", t, np.abs(p)),
                              ("|p| steady rate", t, np.abs(steady)),
                              ("ω_n pitch", t, np.asarray(stability.history.natural_frequency_rad_s))],
                             [(f"crossing {k + 1}", c["time_s"], c["frequency_rad_s"])
                              for k, c in enumerate(stability.roll_resonance)])], height=3.2)
    items.append(FigureData(key, "Roll rate against the pitch natural frequency: where they "
                            "cross, the roll passes through resonance with the short-period "
                            "mode (Fig. 14.7). The steady rate is the one the roll would have "
                            "without inertia; the roll lags it, and keeps its spin where the "
                            "air is too thin to change it.", figures.to_svg(fig)))
    rows = tuple((fmt(c["time_s"], 4), fmt(c["altitude_m"], 5),
                  fmt(c["dynamic_pressure_pa"] / 1e3, 3),
                  fmt(c["frequency_rad_s"], 4), c["direction"])
                 for c in stability.roll_resonance)
    if rows:
        items.append(Table("ROLL RESONANCE: crossings of |p| and ω_n (direction: rising when "
                           "|p| climbs through ω_n, falling when it drops through it). A "
                           "crossing at high dynamic pressure is the dangerous one: the pitch "
                           "response there carries the largest loads",
                           ("time [s]", "altitude [m]", "q̄ [kPa]", "frequency [rad/s]",
                            "direction"), rows))
    else:
        items.append(Row("Roll resonance", "none: the roll rate never meets the pitch "
                         "natural frequency"))
    return items


# ------------------------------------------------------------------------------- wind
def wind_section(results: Results, stage_names=()) -> list:
    """Still air against a head wind of the file's wind speed; ``stage_names`` (stage 1
    first) for the staged flights of a multi-stage vehicle: the turn by each stage's burnout
    and the tilt at each upper stage's ignition."""
    calm, head, flight = results.flight_calm, results.flight_head_wind, results.flight
    wind = results.vehicle.environment.wind
    if calm is None or head is None:
        return [Row("Wind", "the vehicle file sets no wind: no weathercocking to show")]
    items: list = []
    def end_x(f):
        return float(f.frame["x"].iloc[-1])

    # the vehicle file's wind drawn only where it differs from both others (a wind blowing
    # straight down the launch plane is the head wind itself: one curve, said so)
    same_as_head = flight is not None and np.isclose(end_x(flight), end_x(head))
    curves = [("still air", calm.frame["x"].to_numpy(), calm.frame["altitude"].to_numpy()),
              (f"{wind.speed:.3g} m/s head wind" + (", the vehicle file's wind" if
                                                      same_as_head else ""),
               head.frame["x"].to_numpy(), head.frame["altitude"].to_numpy())]
    if flight is not None and not (np.isclose(end_x(flight), end_x(calm)) or same_as_head):
        curves.append(("vehicle file's wind (in-plane part)", flight.frame["x"].to_numpy(),
                       flight.frame["altitude"].to_numpy()))
    fig = figures.xy_lines([("downrange [m]", "altitude [m]", curves, [])], height=3.6)
    items.append(FigureData("wind", "Trajectories in still air and with the vehicle file's wind "
                            "speed as a head wind in the launch plane: a statically stable "
                            "vehicle turns into the wind (weathercocking).", figures.to_svg(fig)))
    sc, sh = calm.summary(), head.summary()
    rows = (("apogee [m]", fmt(sc["apogee_m"], 5), fmt(sh["apogee_m"], 5)),
            ("apogee downrange [m]", fmt(sc["apogee_downrange_m"], 4, zero_below=1e-6),
             fmt(sh["apogee_downrange_m"], 4, zero_below=1e-6)),
            ("max α [deg]", fmt(max_powered_alpha_deg(calm), 3, zero_below=1e-3),
             fmt(max_powered_alpha_deg(head), 3, zero_below=1e-3)),
            ("max q·α [kPa rad]", fmt(sc["max_q_alpha_pa_rad"] / 1e3, 3, zero_below=1e-4),
             fmt(sh["max_q_alpha_pa_rad"] / 1e3, 3, zero_below=1e-4)))
    items.append(Table("Still air against a head wind (max α over the powered flight)",
                       ("", "still air", f"head wind {wind.speed:.3g} m/s"), rows))
    note = "flight-path angle in still air minus with the head wind"
    if not stage_names:
        items.append(Row("Weathercocking", f"the flight path turns "
                         f"{weathercock_angle(results):.3g}° further into the wind by burnout",
                         note=note))
        return items
    events = flight.events

    def stage(k):
        return f"stage {k} ({stage_names[k - 1]})"

    burnouts = sorted((float(events[f"stage{k}_burnout"]["time_s"]), k)
                      for k in range(1, len(stage_names) + 1) if f"stage{k}_burnout" in events)
    items.append(Row("Weathercocking", "the flight path turns " + ", ".join(
        f"{weathercock_angle(results, t):.3g}° further into the wind by {stage(k)} burnout "
        f"(t = {t:.3g} s)" for t, k in burnouts), note=note))
    for t, k in sorted((float(events[f"stage{k}_ignition"]["time_s"]), k)
                       for k in range(1, len(stage_names) + 1)
                       if f"stage{k}_ignition" in events):
        if t <= 0.0:
            continue
        g_calm, g_head = _path_angles(results, t)
        items.append(Row(f"Tilt at {stage(k)} ignition", f"{90.0 - math.degrees(g_head):.3g}° "
                         f"from vertical into the head wind, {90.0 - math.degrees(g_calm):.3g}° "
                         f"in still air (t = {t:.3g} s)",
                         note="90° less the flight-path angle; an upper stage lights on the "
                              "path the lower ones left it"))
    return items
