"""Report sections "Drag" and "Drag losses and culmination altitude": data for the templates."""

from __future__ import annotations

import math

import numpy as np

from aerorep.report import figures
from aerorep.report.context_types import FigureData, Row, Table, fmt
from aerorep.results import TABLE_MACH, Results

#: The stacked components of the drag figure: (label, column prefix) in stacking order.
STACK = (("skin friction", "CD_friction"), ("pressure (boattail, fin edges)", "CD_pressure"),
         ("wave (nose, shoulders, fins)", "CD_wave"), ("base", "CD_base"))


def drag_summary(results: Results) -> dict:
    """The drag keys of summary.json: the (14.2-17) fit of the build-up and C_D0 at the
    design Mach."""
    drag = results.drag
    fit = drag.fit
    frame = drag.power_off.frame
    i = int(np.argmin(np.abs(drag.mach - results.design_mach)))
    return {
        "drag_source": drag.used,
        "cd0_at_design_mach": float(frame["CD0"].iloc[i]),
        "drag_fit": {"a": fit.a, "c": fit.c, "a_prime": fit.a_prime, "b_prime": fit.b_prime,
                     "rms": drag.fit_errors["rms"], "max_abs": drag.fit_errors["max_abs"],
                     "equation": "(14.2-17)"},
    }


def drag_section(results: Results) -> list:
    """Tables and figures of the drag build-up."""
    vehicle, drag = results.vehicle, results.drag
    off, on = drag.power_off.frame, drag.power_on.frame
    mach = drag.mach
    items: list = []

    # stacked components with the fit and the power-on total beside them
    components = [(label, off[column].to_numpy()) for label, column in STACK
                  if np.any(off[column].to_numpy() != 0.0)]  # as the table leaves them out
    overlays = [("(14.2-17) fit of the build-up", mach, drag.fit.cd_at(mach)),
                ("total, power on", mach, on["CD0"].to_numpy())]
    if vehicle.drag is not None:
        overlays.append(("vehicle file's drag law (used in flight)", mach,
                         vehicle.drag.cd_at(mach)))
    fig = figures.stacked_components(mach, components, "Mach number", "C_D0 [-] on S",
                                     overlays, height=3.9)
    items.append(FigureData(
        "drag-mach", "Zero-lift drag build-up against Mach, power off, stacked by component, "
        "at the launch site's Reynolds number; lines: the chapter's (14.2-17) law fitted to "
        "it, the power-on total" + (", and the vehicle file's own law" if vehicle.drag else "")
        + ".", figures.to_svg(fig)))

    # component table at a few Mach numbers
    picks = [m for m in TABLE_MACH if m <= mach.max() + 1e-9]
    rows_at = [int(np.argmin(np.abs(mach - m))) for m in picks]
    header = ("component", "method") + tuple(f"M {m:g}" for m in picks)
    rows = []
    for name, label, method in drag.power_off.components:
        values = off[name].to_numpy()
        if not np.any(np.abs(values) > 0):
            continue
        rows.append((label, method) + tuple(fmt(values[i], 3) for i in rows_at))
    for label, column in (("total C_D0, power off", "CD0"), ("base drag, power on", "CD_base"),
                          ("total C_D0, power on", "CD0")):
        source = on if "power on" in label else off
        rows.append((label, "sum of the components" if "total" in label else
                     _power_on_base_words(results.vehicle))
                    + tuple(fmt(source[column].iloc[i], 3) for i in rows_at))
    items.append(Table("Zero-lift drag coefficient by component on S = π d²/4, power off "
                       "(a component zero at every Mach number is left out). coefficients.csv "
                       "carries the subtotals: C_D = CD_friction + CD_pressure + CD_wave + "
                       "CD_base + CD_induced, each of the first three the sum of its rows "
                       "here; CD_fins is the fins' share of them, not a further term.",
                       header, tuple(rows)))

    fit, err = drag.fit, drag.fit_errors
    items.append(Row("(14.2-17) fit of the build-up",
                     f"C_D = {fit.a:.4g} {_signed(fit.c)} M⁸ (M < 1); "
                     f"{fit.a_prime:.4g} {_signed(fit.b_prime)}/M (M ≥ 1)",
                     note=f"least squares, continuous at M 1: RMS error {err['rms']:.3g}, "
                          f"largest {err['max_abs']:.3g} or {100 * err['max_rel']:.2g} %, "
                          f"Mach 0.1 to {mach.max():.2g}"))
    used = ("the vehicle file's drag law: " + _law_words(vehicle.drag)
            if vehicle.drag is not None else "this build-up (with the Reynolds number of each "
            "moment of the flight, power on while the motor burns)")
    items.append(Row("Drag used in the flight", used))
    items.append(Row("Drag due to lift", "C_N sin α (14.2-16), from the normal-force build-up "
                     "(the body's cross-flow lift included)"))
    return items


def _signed(value: float) -> str:
    """'+ 0.93' or '− 0.3125': a term of a sum, its sign as the operator."""
    return f"{'−' if value < 0 else '+'} {abs(value):.4g}"


def _power_on_base_words(vehicle) -> str:
    """How the power-on base drag differs from the power-off one."""
    from aerorep.aero.drag.base import DEFAULT_NOZZLE_FRACTION

    de = getattr(vehicle.propulsion, "nozzle_exit_diameter", None)
    exit_words = (f"its {de * 1e3:.4g} mm exit" if de is not None else
                  f"an exit of {DEFAULT_NOZZLE_FRACTION:g} of the base diameter, assumed "
                  "(motor.nozzle_exit_diameter sets it)")
    return f"the jet fills the nozzle, {exit_words}: the base drag acts on the rest"


def _law_words(drag) -> str:
    if drag.kind == "fit":
        return (f"(14.2-17) with a = {drag.a:g}, c = {drag.c:g}, a' = {drag.a_prime:g}, "
                f"b' = {drag.b_prime:g}")
    return f"table of {len(drag.mach)} points, Mach {drag.mach[0]:g} to {drag.mach[-1]:g}"


def drag_loss_section(results: Results) -> list:
    """Section 14.4 for the vehicle: K, psi0, culmination altitude map and the optimum psi0."""
    study = results.drag_loss
    data = study.to_json_dict()
    own = data.get("vehicle", {})
    items: list = []
    rows = [
        ("Drag parameter K = S/(M0 g0)", fmt(own.get("K_m2_per_MN")), "m²/MN", "(14.4-2)"),
        ("Thrust-to-weight psi0 (average thrust)", fmt(own.get("psi0")), "",
         f"peak {fmt(own.get('psi0_max'), 3)}"),
        ("Mass ratio Λ", fmt(own.get("mass_ratio")), "", ""),
        ("Specific impulse", fmt(own.get("specific_impulse_s")), "s", "total impulse / (m_p g0)"),
        ("Vertical culmination altitude, constant-thrust equivalent",
         fmt(own.get("culmination_altitude_m")), "m", "above the site"),
    ]
    items.append(Table("The vehicle on the chapter's K–psi0 map (14.4)",
                       ("quantity", "value", "unit", "note"), tuple(rows)))
    curves = []
    for k, altitude in zip(data["K_m2_per_MN"], data["culmination_altitude_m"]):
        curves.append((f"K = {k:.3g}", study.psi0, np.asarray(altitude, dtype=float) / 1e3))
    points = []
    if own.get("culmination_altitude_m") is not None:
        points.append(("this vehicle", own["psi0"], own["culmination_altitude_m"] / 1e3))
    fig = figures.xy_lines([("initial thrust-to-weight psi0", "culmination altitude [km]",
                             curves, points)], height=3.8)
    items.append(FigureData(
        "drag-loss", "Culmination altitude of a vertical ascent with constant thrust against "
        "psi0 for a grid of drag parameters K [m²/MN] (the chapter's Fig. 14.8 for this "
        f"vehicle: {study.scaling}); {study.atmosphere}, {study.gravity.replace('_', '-')} "
        "gravity.", figures.to_svg(fig)))
    from aerorep.studies.drag_loss import OPTIMUM_SEARCH_PSI0

    header = ("K [m²/MN]", "optimum psi0", "altitude at optimum [km]", "impulsive shot [km]")
    table_rows = []
    top = OPTIMUM_SEARCH_PSI0[1]
    for k, opt, alt, imp in zip(data["K_m2_per_MN"], data["optimum_psi0"],
                                data["optimum_altitude_m"], data["impulsive_shot_altitude_m"]):
        known = alt is not None and math.isfinite(alt)
        # no interior optimum: the altitude still rises at the top of the search, below
        # the impulsive shot it tends to
        at = ("—" if not known else fmt(alt / 1e3, 4) if opt is not None
              else f"{fmt(alt / 1e3, 4)} at psi0 {fmt(top, 3)}, the search's top")
        table_rows.append((fmt(k, 3), "impulsive (no interior optimum)" if opt is None
                           else fmt(opt, 3), at, fmt(imp / 1e3, 4)))
    items.append(Table("Best constant thrust-to-weight for each K, and the impulsive shot "
                       "(all Δv at lift-off, then a coast with drag)", header, tuple(table_rows)))
    items.extend(_k_psi_map(own))
    items.extend(_optimum_programme(results))
    return items


def _k_psi_map(own: dict) -> list:
    from aerorep.studies.drag_loss import table14_1_map

    table = table14_1_map().dropna(subset=["K_m2_per_MN", "psi0"])
    points = [(row["vehicle"], float(row["psi0"]), float(row["K_m2_per_MN"]))
              for _, row in table.iterrows()]
    if own:
        points.append(("this vehicle", float(own["psi0"]), float(own["K_m2_per_MN"])))
    fig = figures.xy_lines([("initial thrust-to-weight psi0", "K [m²/MN]", [], points)],
                           height=3.4)
    rows = tuple((row["vehicle"], fmt(row["diameter_m"], 3), fmt(row["liftoff_mass_kg"], 4),
                  fmt(row["K_m2_per_MN"], 3), fmt(row["psi0"], 3), row["source"])
                 for _, row in table.iterrows())
    return [FigureData("k-psi-map", "The vehicle beside the chapter's Table 14.1 vehicles on "
                       "the K–psi0 map, K recomputed from each one's diameter and lift-off mass.",
                       figures.to_svg(fig)),
            Table("Table 14.1 vehicles, K = S/(M0 g0) recomputed (14.4-2)",
                  ("vehicle", "d [m]", "M0 [kg]", "K [m²/MN]", "psi0", "source"), rows)]


def full_thrust_restarts(time, thrust, bound: float, burn_time: float) -> int:
    """How often a thrust programme returns to full thrust (at least 0.9 of ``bound``) after
    falling below 0.1 of it, before ``burn_time``: 0 for full thrust, singular arc, coast."""
    t = np.asarray(time, dtype=float)
    level = np.asarray(thrust, dtype=float)[t <= burn_time] / bound
    restarts, low = 0, False
    for x in level:
        if x < 0.1:
            low = True
        elif x >= 0.9 and low:
            restarts, low = restarts + 1, False
    return restarts


def _optimum_programme(results: Results) -> list:
    opt = results.optimum_thrust
    if opt is None:
        return [Row("Optimum thrust programme", "not computed (the collocation did not "
                    "converge for this vehicle)")]
    p = opt.programme
    fig = figures.time_histories(p.time, [
        ("thrust / M0 g0 [-]", p.thrust),
        ("speed [m/s]", p.speed),
        ("altitude [km]", p.altitude / 1e3),
    ], burn_time=p.burn_time)
    restarts = full_thrust_restarts(p.time, p.thrust, opt.max_thrust_to_weight, p.burn_time)
    shape = ("full thrust, a singular arc that holds drag and weight in balance, then the "
             "coast" if not restarts else
             f"full thrust, then the thrust falls to zero and returns to full {restarts} "
             f"time{'s' if restarts > 1 else ''} before burnout: the optimum coasts inside the "
             "burn, which the collocation's nodes resolve only roughly; read the gain as an "
             "estimate, not the programme as one to fly")
    return [
        FigureData("goddard", "Optimum thrust programme of a vertical ascent at this vehicle's "
                   f"K = {opt.K_m2_per_MN:.3g} m²/MN, I_sp and mass ratio (the Goddard problem, "
                   f"direct collocation with IPOPT): {shape}; dashed: end of the burn.",
                   figures.to_svg(fig)),
        Row("Gain of the optimum programme", f"{opt.resimulated_altitude / 1e3:.4g} km against "
            f"{opt.best_constant_altitude / 1e3:.4g} km for the best constant thrust "
            f"(psi0 {opt.best_constant_psi0:.3g})", note=f"+{100 * opt.gain_fraction:.2g} %; "
            f"thrust bounded by psi ≤ {opt.max_thrust_to_weight:.3g}; the programme flown again "
            "on the exact drag law and atmosphere"),
    ]
