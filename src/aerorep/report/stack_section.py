"""Report section "Stages": the configurations of a multi-stage vehicle, the staged flight's
events, and the static and dynamic stability of every configuration that flies."""

from __future__ import annotations

import itertools
import math
import os

import numpy as np

from aerorep.report import figures
from aerorep.report.context_types import FigureData, Row, Table, fmt
from aerorep.report.flight_section import (
    CP_ERROR_KEY,
    lowest_damping_in_window,
    margin_with_cp_error,
    stability_window,
    window_edge_words,
)
from aerorep.results import TABLE_MACH


def stack_summary(stack_results) -> dict:
    """summary.json keys of the stages: per configuration its margins (with the lowest margin
    less the CP error found in validation, in its own calibres) and damping."""
    out = []
    for c in stack_results.configurations:
        entry = {"configuration": c.index + 1, "name": c.vehicle.name,
                 "static_margin_cal": {k: _clean(v) for k, v in c.static_margin.items()}}
        allowed = margin_with_cp_error(c.flight, c.coefficients.method_set)
        entry[CP_ERROR_KEY] = None if allowed is None else (
            None if allowed.lowest is None else _clean(allowed.lowest))
        if c.losses is not None:
            lb = c.losses
            entry["velocity_budget_m_s"] = {
                "ideal_delta_v": lb.ideal_delta_v, "gravity_loss": lb.gravity_loss,
                "drag_loss": lb.drag_loss, "remainder": lb.remainder,
                "initial_speed": lb.initial_speed, "burnout_speed": lb.burnout_speed,
                "residual": lb.residual}
        if c.stability is not None:
            entry["damping_ratio_min"] = _clean(c.stability.minimum_damping_ratio())
            entry["short_period"] = {name: {k: _clean(v) for k, v in p.items()}
                                     for name, p in c.stability.points.items()}
            entry["roll_resonance"] = [{k: v for k, v in x.items() if k != "index"}
                                       for x in c.stability.roll_resonance]
        out.append(entry)
    return {"configurations": out}


def stack_damping_in_window(stack_results, fraction: float):
    """(lowest damping ratio, words) of the configurations over the staged flight's
    stability window (:func:`aerorep.report.flight_section.stability_window`; the
    configurations' histories share the staged flight's clock), None if none is known."""
    window = stability_window(stack_results.flight, fraction)
    if window is None:
        return None
    best = None
    for c in stack_results.configurations:
        lowest = lowest_damping_in_window(c.stability, window.end)
        if lowest is not None and (best is None or lowest[0] < best[0]):
            best = (*lowest, c)
    if best is None:
        return None
    history = best[2].stability.history
    return best[0], (f"{window.words()}; found at t = {best[1]:.3g} s, configuration "
                     f"{best[2].index + 1}"
                     + window_edge_words(history.time_s, history.damping_ratio, best[1],
                                         window.end, "min", "ζ"))


def _clean(value):
    value = float(value)
    return value if math.isfinite(value) else None


def stack_section(stack_results) -> list:
    items: list = []
    rows = []
    for c in stack_results.configurations:
        v = c.vehicle
        rows.append((str(c.index + 1), v.name, fmt(v.length, 4), fmt(v.liftoff_mass, 4),
                     v.motor.designation or "—", fmt(c.static_margin["start"], 3),
                     fmt(c.static_margin["min"], 3), fmt(c.static_margin["max"], 3),
                     "—" if c.stability is None else fmt(c.stability.minimum_damping_ratio(), 3)))
    items.append(Table(
        "Configurations that fly, in flight order: # 1 is the whole stack on the bottom "
        "stage's motor, the last is stage 1 (the upper stage) alone; each carries stage 1 "
        "down to the stage whose motor it burns, and stages keep their numbers. "
        "Margin at the start of its flight (rail exit or separation), minimum and maximum; "
        "lowest damping ratio (14.3-8)",
        ("#", "configuration", "length [m]", "mass at ignition [kg]", "motor",
         "margin start [cal]", "min [cal]", "max [cal]", "ζ min"), tuple(rows)))
    items.extend(stack_configuration_tables(stack_results))
    items.append(Row("Staging events", "ignition, burnout and separation of every stage are "
                     "in the events table of section 'Flight'"))
    curves = []
    for c in stack_results.configurations:
        if c.flight is None:
            continue
        f = c.flight.frame
        free = f[(f["phase"] != "rail") & (f["airspeed"] > 1.0)]
        curves.append((f"configuration {c.index + 1}", free["time"].to_numpy(),
                       free["static_margin"].to_numpy()))
    fig = figures.xy_lines([("time from ignition [s]", "static margin [calibres]", curves, [])],
                           height=3.2)
    items.append(FigureData("stack-margin", "Static margin of each configuration over its "
                            "part of the flight.", figures.to_svg(fig)))
    zcurves = [(f"configuration {c.index + 1}", np.asarray(c.stability.history.time_s),
                np.asarray(c.stability.history.damping_ratio))
               for c in stack_results.configurations if c.stability is not None]
    if zcurves:
        fig = figures.xy_lines([("time from ignition [s]", "damping ratio (14.3-8) [-]",
                                 zcurves, [])], height=3.0)
        items.append(FigureData("stack-damping", "Short-period damping ratio of each "
                                "configuration over its part of the flight.",
                                figures.to_svg(fig)))
    for c in stack_results.configurations:
        if c.stability is None:
            continue
        prow = tuple((name.replace("_", " "), fmt(p["time_s"], 3),
                      fmt(p["natural_frequency_rad_s"], 4), fmt(p["damping_ratio"], 3),
                      fmt(p["damping_ratio_with_normal_force"], 3), fmt(p["time_to_half_s"], 3),
                      fmt(p["period_s"], 3)) for name, p in sorted(
                          c.stability.points.items(), key=lambda item: item[1]["time_s"]))
        items.append(Table(f"Configuration {c.index + 1}: short-period mode",
                           ("point", "time [s]", "ω_n [rad/s]", "ζ (14.3-8)", "ζ with Z_α",
                            "t½ [s]", "period [s]"), prow))
        if c.stability.roll_resonance:
            items.append(Row(f"Configuration {c.index + 1}: ROLL RESONANCE",
                             ", ".join(f"t = {x['time_s']:.3g} s" for x in
                                       c.stability.roll_resonance)))
    items.append(Row("Model", "each configuration is flown from the state the one before left "
                     "at separation (position and velocity of the nose continuous, the state "
                     "moved to the new cg); a coast between separation and ignition; the spent "
                     "stages' own flights are not followed"))
    items.append(_velocity_budget_table(stack_results))
    items.extend(_coast_rows(stack_results))
    return items


def _coast_rows(stack_results) -> list:
    """What the speed loses between one burn and the next (the budgets do not chain)."""
    rows = []
    confs = stack_results.configurations
    for before, after in itertools.pairwise(confs):
        if before.losses is None or after.losses is None:
            continue
        stack, flight = stack_results.stack, stack_results.flight
        t0 = flight.stage_event_time(stack.bottom_stage(before.index).index, "burnout")
        t1 = flight.stage_event_time(stack.bottom_stage(after.index).index, "ignition")
        loss = before.losses.burnout_speed - after.losses.initial_speed
        rows.append(Row(f"Coast between burns {before.index + 1} and {after.index + 1}",
                        f"the speed falls from {fmt(before.losses.burnout_speed, 4)} to "
                        f"{fmt(after.losses.initial_speed, 4)} m/s ({fmt(loss, 3)} m/s) from "
                        f"t = {fmt(t0, 3)} to {fmt(t1, 3)} s",
                        note="gravity and drag, with the separation between"))
    return rows


def _velocity_budget_table(stack_results) -> Table:
    """Velocity budget of every burn: :func:`aerorep.results_stack.burn_velocity_budget`."""
    rows = []
    for c in stack_results.configurations:
        lb = c.losses
        name = f"{c.index + 1} ({c.vehicle.motor.designation or 'motor'})"
        if lb is None:
            rows.append((name, "not flown to burnout") + ("—",) * 6)
            continue
        rows.append((name, fmt(lb.ideal_delta_v, 5), fmt(lb.gravity_loss, 4),
                     fmt(lb.drag_loss, 4), fmt(lb.remainder, 5), fmt(lb.initial_speed, 4),
                     fmt(lb.burnout_speed, 5), fmt(lb.residual, 3)))
    return Table(
        "Velocity budget of each burn (14.4) [m/s]: ideal Δv = I_sp g0 ln(M_ignition/M_burnout) "
        "of the configuration flying, less the gravity loss ∫ g sin γ dt and the drag loss "
        "∫ D/M dt from its ignition to its burnout, is the speed gained from the speed at "
        "ignition; the residual (thrust off the velocity, integration) is shown",
        ("configuration (motor)", "ideal Δv", "gravity loss", "drag loss", "remainder",
         "speed at ignition", "speed at burnout", "residual"), tuple(rows))


# ------------------------------------------------------------ the stack in the other sections
def stage_motors(stack_results) -> list[dict]:
    """summary.json ``motors``: every stage's motor in firing order, with the staged
    flight's ignition and burnout times [s from lift-off] (None where not reached)."""
    stack, flight = stack_results.stack, stack_results.flight
    out = []
    for stage in sorted(stack.stages, key=lambda s: stack.times.ignition[s.index]):
        motor = stage.propulsion.motor
        out.append({
            "stage": stage.index + 1, "stage_name": stage.name,
            "designation": motor.designation, "file": os.path.basename(motor.source or ""),
            "total_impulse_n_s": motor.total_impulse, "burn_time_s": motor.burn_time,
            "propellant_mass_kg": motor.propellant_mass,
            "specific_impulse_s": motor.specific_impulse,
            "ignition_time_s": flight.stage_event_time(stage.index, "ignition"),
            "burnout_time_s": flight.stage_event_time(stage.index, "burnout"),
        })
    return out


def stack_motor_items(stack_results) -> list:
    """Section "Motor" of a multi-stage vehicle: every stage's motor and its thrust over
    the staged flight's clock."""
    motors = stage_motors(stack_results)
    stages = {s.index + 1: s for s in stack_results.stack.stages}
    rows = []
    for m in motors:
        prop = stages[m["stage"]].propulsion
        rows.append((f"{m['stage']} ({m['stage_name']})", m["designation"] or "—",
                     m["file"] or "—", fmt(m["total_impulse_n_s"]), fmt(m["burn_time_s"]),
                     fmt(prop.motor.average_thrust), fmt(m["propellant_mass_kg"]),
                     fmt(m["specific_impulse_s"]), fmt(m["ignition_time_s"], 4),
                     fmt(m["burnout_time_s"], 4)))
    total = sum(m["total_impulse_n_s"] for m in motors)
    fired = sum(m["total_impulse_n_s"] for m in motors if m["ignition_time_s"] is not None)
    spent = "" if fired == total else (
        f", of which {fmt(fired)} N s fired (the flight ended before a motor lit: '—')")
    table = Table(f"Motors in firing order: {fmt(total)} N s loaded{spent}. Ignition and "
                  "burnout from lift-off, as flown", (
                      "stage", "motor", "file", "total impulse [N s]", "burn time [s]",
                      "average thrust [N]", "propellant [kg]", "I_sp [s]", "ignition [s]",
                      "burnout [s]"), tuple(rows))
    curves = []
    for m in motors:
        motor = stages[m["stage"]].propulsion.motor
        t0 = m["ignition_time_s"]
        if t0 is None:
            continue
        t = np.union1d(np.linspace(0.0, motor.burn_time * 1.05, 300), motor.time)
        curves.append((f"stage {m['stage']}: {motor.designation or 'motor'}", t0 + t,
                       motor.thrust_at(t)))
    items: list = [table]
    if curves:
        fig = figures.xy_lines([("time from lift-off [s]", "thrust [N]", curves, [])],
                               height=2.6)
        items.append(FigureData("thrust", "Thrust of every stage's motor against the staged "
                                "flight's time (each curve from its ignition).",
                                figures.to_svg(fig)))
    return items


def stack_configuration_tables(stack_results) -> list:
    """Mass and aerodynamics of every configuration that flies, each in its own calibres
    (the sections before this one describe configuration 1, the whole stack)."""
    from aerorep.aero.drag import drag_coefficients
    from aerorep.vehicle.mass import mass_properties

    mass_rows, aero_rows = [], []
    for c in stack_results.configurations:
        v = c.vehicle
        if c.flight is None:  # the flight ended before this configuration's turn
            mass_rows.append((str(c.index + 1),) + ("did not fly",) + ("—",) * 6)
            aero_rows.append((str(c.index + 1), "did not fly") + ("—",) * 4)
            continue
        burn = v.motor.burn_time
        mp = mass_properties(v, np.array([0.0, burn]))
        mass_rows.append((str(c.index + 1), fmt(v.reference_diameter * 1e3, 4),
                          fmt(v.dry.mass, 4), fmt(float(mp.mass[0]), 4), fmt(float(mp.mass[1]), 4),
                          fmt(float(mp.cg[0]), 4), fmt(float(mp.cg[1]), 4),
                          fmt(float(mp.pitch_inertia[0]), 4)))
        frame = c.coefficients.frame
        zero = frame[frame["alpha"] == 0.0]
        # the table's Mach numbers up to the first at or above the fastest it flies
        flown = float(c.flight.frame["mach"].max())
        table_mach = [m for m in TABLE_MACH if zero["mach"].min() <= m <= zero["mach"].max()]
        reached = [m for m in table_mach if m >= flown]
        table_mach = [m for m in table_mach if m < flown] + reached[:1]
        cd0 = (drag_coefficients(v, np.array(table_mach)).frame["CD0"].to_numpy()
               if v.drag is None else v.drag.cd_at(np.array(table_mach)))
        for m, cd in zip(table_mach, cd0):
            row = zero.iloc[int(np.argmin(np.abs(zero["mach"].to_numpy() - m)))]
            margin = (row["x_np"] - float(mp.cg[0])) / v.reference_diameter
            aero_rows.append((str(c.index + 1), fmt(m, 3), fmt(row["CN_alpha"], 4),
                              fmt(row["x_np"], 4), fmt(margin, 3), fmt(float(cd), 3)))
    return [
        Table("Mass of every configuration: dry mass (the spent stages gone; for a lower "
              "configuration the stages above it count with their propellant, as the "
              "Mass section's dry mass does), mass, cg and pitch inertia at its motor's "
              "ignition and burnout",
              ("#", "d_ref [mm]", "dry [kg]", "mass at ignition [kg]", "at burnout [kg]",
               "cg at ignition [m]", "at burnout [m]", "I_yy at ignition [kg m²]"),
              tuple(mass_rows)),
        Table("Aerodynamics of every configuration at α = 0 on its own reference area "
              "(section 'Normal force and centre of pressure' gives the methods), up to the "
              "first Mach number at or above the fastest it flies: C_N_α, the neutral point, "
              "the margin about the cg at its ignition in its own calibres, and the zero-lift "
              "drag power off at the launch site's Reynolds number",
              ("#", "Mach", "C_N_α [1/rad]", "x_np [m]", "margin at ignition [cal]", "C_D0"),
              tuple(aero_rows)),
    ]


def stack_input_files(stack_results) -> list[dict]:
    """summary.json ``input_files`` of a multi-stage vehicle: the stages file and every
    configuration's motor and drag files, each once, with its SHA-256."""
    from aerorep.report.context import input_files

    out: list[dict] = []
    for c in stack_results.configurations:
        for entry in input_files(c.vehicle):
            if entry not in out:
                out.append(entry)
    return out


def stack_roll_items(stack_results) -> list:
    """Section "Roll" of a multi-stage vehicle: :func:`roll_section` for every configuration
    that flies, each from the spin the one before left it."""
    from types import SimpleNamespace

    from aerorep.report.flight_section import roll_section

    items: list = []
    for c in stack_results.configurations:
        if c.stability is None:
            continue
        items.append(Row(f"Configuration {c.index + 1}", c.vehicle.name))
        start = ("p = 0 at rail exit" if c.index == 0 else
                 f"the roll rate configuration {c.index} left at separation")
        items.extend(roll_section(SimpleNamespace(vehicle=c.vehicle, stability=c.stability),
                                  key=f"roll-{c.index + 1}", start=start))
    return items or [Row("Roll", "not evaluated: no free flight")]
