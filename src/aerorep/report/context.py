"""Everything the report shows, computed once, as plain data for the templates.

Units are converted for display here (and only here, on the way out): lengths
in m or mm, angles in degrees. Templates only lay the data out.
"""

from __future__ import annotations

import dataclasses
import math
import os
from dataclasses import dataclass, field
from datetime import UTC, datetime

import numpy as np

from aerorep import __version__
from aerorep.atmosphere import us1976
from aerorep.errors import AerorepError
from aerorep.report import figures
from aerorep.report.aero_section import aero_section, design_point_summary
from aerorep.report.context_types import FigureData, Row, Section, Table, fmt
from aerorep.report.drag_section import drag_loss_section, drag_section, drag_summary
from aerorep.report.flight_section import (
    CP_ERROR_KEY,
    dynamic_section,
    flight_section,
    flight_summary,
    requirement_figures,
    roll_section,
    static_section,
    wind_section,
)
from aerorep.results import Results
from aerorep.review import evaluate_requirements
from aerorep.vehicle.mass import MassProperties
from aerorep.vehicle.model import Vehicle


@dataclass(frozen=True, slots=True, kw_only=True)
class ReportContext:
    """The data of one report; :mod:`aerorep.report.render` lays it out."""

    title: str
    vehicle_name: str
    revision: str
    description: str
    generated: str
    version: str
    input_file: str
    input_sha256: str
    input_text: str
    input_files: tuple[dict, ...]
    key_figures: tuple[Row, ...]
    sections: list[Section] = field(default_factory=list)
    summary: dict = field(default_factory=dict)
    appendices: list[Section] = field(default_factory=list)


def build_timestamp() -> datetime:
    """The report date: ``SOURCE_DATE_EPOCH`` when set (reproducible builds), else now."""
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    if epoch is not None:
        if not epoch.strip().isdigit():
            raise AerorepError(f"SOURCE_DATE_EPOCH must be a whole number of seconds since "
                               f"1970-01-01 UTC, got {epoch[:40]!r}")
        return datetime.fromtimestamp(int(epoch), tz=UTC)
    return datetime.now(tz=UTC).replace(microsecond=0)



def build_context(results: Results, *, timestamp: datetime | None = None,
                  openrocket=None, stack=None, dispersion=None) -> ReportContext:
    """Format ``results`` into the report's tables, figures and summary.

    The figures are drawn together at the end (:func:`aerorep.report.figures.draw`), in
    parallel inside :func:`aerorep.parallel.lanes`. See :func:`_context` for the rest.
    """
    context, pending = undrawn_context(results, timestamp=timestamp, openrocket=openrocket,
                                       stack=stack, dispersion=dispersion)
    return with_figures(context, figures.draw(pending))


def undrawn_context(results: Results, *, timestamp: datetime | None = None,
                    openrocket=None, stack=None, dispersion=None,
                    ) -> tuple[ReportContext, list[figures.PendingFigure]]:
    """:func:`build_context` before its figures are drawn: the context, whose figures are
    :class:`~aerorep.report.figures.PendingFigure`, and those figures in the order made
    (:func:`with_figures` puts their SVG in)."""
    with figures.drawn_later() as pending:
        context = _context(results, timestamp=timestamp, openrocket=openrocket, stack=stack,
                           dispersion=dispersion)
    return context, pending


def pending_in_document_order(context: ReportContext) -> list[figures.PendingFigure]:
    """The pending figures of an :func:`undrawn_context` in the order the report shows them
    (each once)."""
    return list(dict.fromkeys(
        item.svg for section in context.sections + context.appendices for item in section.items
        if isinstance(item, FigureData) and isinstance(item.svg, figures.PendingFigure)))


def with_figures(context: ReportContext, svg: dict[int, str]) -> ReportContext:
    """A copy of ``context`` whose pending figures are the SVG text ``svg[id(pending)]``
    (the drawn figure, or a placeholder of its size)."""
    def items(section: Section) -> Section:
        return dataclasses.replace(section, items=[
            FigureData(item.key, item.caption, svg[id(item.svg)])
            if isinstance(item, FigureData) and id(item.svg) in svg else item
            for item in section.items])

    return dataclasses.replace(context, sections=[items(s) for s in context.sections],
                               appendices=[items(s) for s in context.appendices])


def _context(results: Results, *, timestamp: datetime | None = None,
             openrocket=None, stack=None, dispersion=None) -> ReportContext:
    """Format ``results`` into the report's tables, figures and summary.

    ``openrocket``: an :class:`~aerorep.openrocket_compare.OpenRocketComparison` (section
    "OpenRocket comparison"). ``stack``: the :class:`~aerorep.results_stack.StackResults` of
    a multi-stage vehicle, whose configuration 1 (the whole stack) ``results`` describes,
    with the staged flight as its ``flight`` (and ``flight_calm``, ``flight_head_wind``):
    the per-configuration stability goes into a section "Stages" in place of "Dynamic
    stability", and "Roll" is per configuration.
    """
    timestamp = timestamp or build_timestamp()
    vehicle = results.vehicle
    motor = vehicle.motor
    at_liftoff, at_burnout = results.liftoff, results.burnout
    table, design_mach = results.coefficients, results.design_mach

    summary = build_summary(vehicle, at_liftoff, at_burnout, timestamp)
    summary["design_mach"] = design_mach
    summary["design_mach_source"] = results.design_mach_source
    summary["aero_method_set"] = table.method_set
    summary["coefficients"] = design_point_summary(results)
    summary["static_margin_at_design_mach_cal"] = {"liftoff": results.static_margin_design[0],
                                                   "burnout": results.static_margin_design[1]}
    summary["static_margin_min_over_mach_cal"] = min(results.static_margin_min)
    summary.update(drag_summary(results))
    summary.update(flight_summary(results))
    figures_, where = requirement_figures(results)
    if stack is not None:
        from aerorep.report.stack_section import (
            stack_damping_in_window,
            stack_input_files,
            stack_summary,
            stage_motors,
        )

        summary.update(stack_summary(stack))
        summary["motors"] = stage_motors(stack)
        summary["stack_total_impulse_n_s"] = sum(m["total_impulse_n_s"]
                                                 for m in summary["motors"])
        summary["input_files"] = stack_input_files(stack)
        zetas = [c.get("damping_ratio_min") for c in summary["configurations"]]
        zetas = [z for z in zetas if z is not None]
        if zetas:
            summary["damping_ratio_min"] = min(zetas)
        judged = stack_damping_in_window(stack, vehicle.requirements.stability_q_fraction)
        if judged is not None:
            figures_["damping_ratio_min"], where["damping_ratio_min"] = judged
    if summary.get("stability_window_end_s") is not None:
        # the judged values beside the rail-exit-to-apogee ones (same keys as the requirements)
        summary["static_margin_judged_cal"] = {"min": figures_.get("static_margin_min"),
                                               "max": figures_.get("static_margin_max")}
        summary["damping_ratio_min_judged"] = figures_.get("damping_ratio_min")
    checks = evaluate_requirements(vehicle.requirements, figures_, where)
    summary["requirements"] = {key: {"limit": c["limit"], "value": c["value"],
                                     "status": c["status"]} for key, c in checks.items()}
    summary.update(_drag_loss_summary(results))
    x_np_design = summary["coefficients"]["x_np"]
    margins = {"design": list(results.static_margin_design), "min": list(results.static_margin_min)}
    table_mach = (float(results.coefficients.frame["mach"].min()),
                  float(results.coefficients.frame["mach"].max()))
    if dispersion is not None:
        # timings vary from run to run: keep summary.json byte-reproducible without them
        summary["dispersion"] = {k: v for k, v in dispersion.summary.items()
                                 if k not in ("elapsed_s", "flight_time_s", "flights_per_second")}
    automatic = _automatic_checks(summary)
    first_motor = "the motor"
    if stack is not None:
        bottom = stack.stack.bottom_stage(0)
        first_motor = f"the stage {bottom.index + 1} ({bottom.name}) motor"
        flown = stack.configurations[0].flight
        first_flies = (f"which flies to M {fmt(float(flown.frame['mach'].max()), 3)}, "
                       if flown is not None else "") + f"its burnout that of {first_motor}"
        from aerorep.report.stack_section import stack_motor_items, stack_roll_items, stack_section
    sections = [
        Section("checks", "Design-review checks", [_requirements_table(checks), automatic]),
        Section("vehicle", "Vehicle",
                [_side_view(vehicle, at_liftoff, at_burnout, x_np_design, design_mach)]
                + _vehicle_tables(vehicle) + [Row("Drag law", summary["drag_law"])]),
        Section("mass", "Mass properties",
                [_mass_table(vehicle, at_liftoff, at_burnout),
                 _mass_figure(results.mass_history, motor.burn_time)]),
        Section("motor", "Motor", [_motor_table(vehicle), _thrust_figure(vehicle)]
                if stack is None else stack_motor_items(stack)),
        Section("aero", "Normal force and centre of pressure", aero_section(results)),
        Section("drag", "Drag", drag_section(results)),
        Section("flight", "Flight", flight_section(
            results, () if stack is None else tuple(s.name for s in stack.stack.stages))),
        Section("static", "Static stability", static_section(
            results, None if stack is None else
            tuple(c.vehicle.reference_diameter for c in stack.configurations))),
        Section("dynamic", "Dynamic stability", dynamic_section(results)),
        Section("roll", "Roll", roll_section(results) if stack is None else
                stack_roll_items(stack)),
        Section("wind", "Wind", wind_section(
            results, () if stack is None else tuple(s.name for s in stack.stack.stages))),
        Section("drag-loss", "Drag losses and culmination altitude", drag_loss_section(results)),
        Section("atmosphere", "Atmosphere", _atmosphere(vehicle, summary.get("apogee_m"))),
    ]
    if stack is not None:
        sections = [sec for sec in sections if sec.id != "dynamic"]
        for sec in sections:
            if sec.id == "mass":
                sec.items.insert(0, Row("Configuration 1", f"the whole stack on "
                                        f"{first_motor}: the upper stages, propellant "
                                        "included, count in its dry mass; section 'Stages' "
                                        "gives the mass of every configuration"))
            elif sec.id == "drag-loss":
                sec.items.insert(0, Row("Configuration 1", "these studies are of the whole "
                                        f"stack on {first_motor} alone, the upper stages "
                                        "carried as inert mass, so their culmination altitude "
                                        "is not the staged flight's apogee "
                                        f"({fmt(summary.get('apogee_m'), 5)} m, section "
                                        "'Flight')" + (
                                            f"; on {first_motor}'s own thrust curve the "
                                            "vertical point-mass ascent culminates at "
                                            f"{fmt(summary['vertical_culmination_altitude_m'])}"
                                            " m (summary.json vertical_culmination_altitude_m)"
                                            if summary.get("vertical_culmination_altitude_m")
                                            is not None else "")))
        at = next(i for i, sec in enumerate(sections) if sec.id == "static") + 1
        sections.insert(at, Section("stages", "Stages", stack_section(stack)))
    if dispersion is not None:
        from aerorep.report.dispersion_section import dispersion_section

        at = next(i for i, sec in enumerate(sections) if sec.id == "drag-loss")
        sections.insert(at, Section("dispersion", "Dispersion",
                                    dispersion_section(dispersion, vehicle.requirements)))
    if openrocket is not None:
        from aerorep.report.openrocket_section import openrocket_section

        sections.insert(-1, Section("openrocket", "OpenRocket comparison",
                                    openrocket_section(openrocket)))
        summary["openrocket_comparison"] = openrocket.frame.to_dict(orient="records")
    key = (
        Row("Length", fmt(vehicle.length), "m"),
        Row("Reference diameter", fmt(vehicle.reference_diameter * 1e3), "mm"),
        Row("Lift-off mass", fmt(summary["liftoff_mass_kg"]), "kg"),
        Row("Total impulse", fmt(motor.total_impulse), "N s") if stack is None else
        Row("Total impulse", fmt(summary["stack_total_impulse_n_s"]), "N s", " + ".join(
            f"{fmt(m['total_impulse_n_s'])} ({m['designation']}, stage {m['stage']}"
            + (")" if m["ignition_time_s"] is not None else ", never lit)")
            for m in summary["motors"])),
        Row("Thrust-to-weight, average / peak",
            f"{fmt(summary['average_thrust_to_weight'], 3)} / "
            f"{fmt(summary['max_thrust_to_weight'], 3)}", "", "over the lift-off weight"
            + ("" if stack is None else f", {first_motor}")),
        Row("Static margin at the design Mach with the lift-off / burnout cg (bounds)",
            f"{fmt(margins['design'][0], 3)} / {fmt(margins['design'][1], 3)}", "calibres",
            f"each cg placed at M {fmt(design_mach, 3)}, whether or not it flies there "
            f"(the margin flown is 'Static margin in flight' below); "
            f"lowest {fmt(min(margins['min']), 3)} over Mach {fmt(table_mach[0], 2)} to "
            f"{fmt(table_mach[1], 2)}" + ("" if stack is None else
                                          f"; configuration 1, {first_flies}")),
        Row("cg lift-off / burnout",
            f"{fmt(summary['cg_liftoff_m'])} / {fmt(summary['cg_burnout_m'])}", "m from nose tip",
            "" if stack is None else f"configuration 1, to the burnout of {first_motor}"),
    )
    if summary.get("apogee_m") is not None:
        margin = summary["static_margin_cal"]
        key = key + (
            Row("Apogee", fmt(summary["apogee_m"], 5), "m above the site",
                f"max Mach {fmt(summary['max_mach'], 3)}"),
            Row("Rail-exit speed", fmt(summary["rail_exit_speed_m_s"], 4), "m/s"),
            Row("Static margin in flight, min / max", f"{fmt(figures_.get('static_margin_min'), 3)}"
                f" / {fmt(figures_.get('static_margin_max'), 3)}", "calibres",
                f"dense-air flight, as judged; rail exit to apogee {fmt(margin['min'], 3)} / "
                f"{fmt(margin['max'], 3)}"),
            Row("Lowest short-period damping ratio", fmt(figures_.get("damping_ratio_min"), 3),
                "", f"(14.3-8), dense-air flight, as judged; to apogee "
                    f"{fmt(summary.get('damping_ratio_min'), 3)}"),
        )
    failed = [k for k, c in summary["requirements"].items() if c["status"] == "fail"]
    if summary["requirements"]:
        key = key + (Row("Design-review checks", "FAIL: " + ", ".join(failed) if failed else
                         "all met" + (" (warnings)" if any(
                             c["status"] == "warn" for c in summary["requirements"].values())
                             else ""), "", "nominal flight, section 1"),)
    flagged = [f"{status}: {check[0][0].lower() + check[0][1:]} ({result})"
               for status in ("FAIL", "WARN") for check in automatic.rows
               for result in [check[1]] if check[2] == status
               and not check[0].startswith("Requirements in the dispersed")]
    if flagged:
        key = key + (Row("Automatic checks", "; ".join(flagged), "",
                         "the checks every report makes, section 1"),)
    failing = _dispersion_failures(summary)
    if summary["requirements"] and failing:
        dispersed = summary["dispersion"]["requirement_failure"]
        worst = sorted(((n, k) for k, n in dispersed["by_requirement"].items() if n),
                       reverse=True)
        key = key + (Row(
            "Dispersed flights failing a requirement", failing[0], "",
            failing[1] + ("; " + ", ".join(f"{k} {n}" for n, k in worst) if worst else "")
            + "; section Dispersion"),)
    return ReportContext(
        appendices=_appendices(results),
        title=f"{vehicle.name}: engineering report",
        vehicle_name=vehicle.name,
        revision=vehicle.revision or "—",
        description=vehicle.description,
        generated=timestamp.strftime("%Y-%m-%d %H:%M UTC"),
        version=__version__,
        input_file=os.path.basename(vehicle.source_file) or "—",
        input_sha256=vehicle.source_sha256,
        input_text=vehicle.source_text,
        input_files=tuple(summary["input_files"]),
        key_figures=key,
        sections=sections,
        summary=summary,
    )


def _appendices(results: Results) -> list[Section]:
    from aerorep.report import appendix

    methods = [Row("Coordinates and units", "x from the nose tip aft along the centre-line, as "
                   "in Cornelisse, Schöyer & Wakker, Rocket Propulsion and Spaceflight Dynamics "
                   "(1979), ch. 14; SI units inside, angles in radians inside and in degrees in "
                   "this report; reference area S = π d²/4"),
               appendix.methods_table()]
    methods += [Row(f"Normal force: {c.label}", c.method) for c in results.coefficients.components]
    if results.drag is not None:
        methods += [Row(f"Drag: {label}", method)
                    for _name, label, method in results.drag.power_off.components]
    out = [Section("methods", "Methods and equations", methods),
           Section("nomenclature", "Nomenclature", [appendix.nomenclature_table()])]
    status = appendix.validation_status_table()
    out.append(Section("validation", "Validation status", [status] if status is not None else
                       [Row("Validation status", "run aerorep validate for the validation "
                            "report of every method")]))
    out.append(Section("data", "Data tables", [appendix.data_table(results)]))
    return out


def build_summary(vehicle: Vehicle, liftoff: MassProperties, burnout: MassProperties,
                  timestamp: datetime) -> dict:
    """The machine-readable ``summary.json``: flat keys with their units in the name."""
    motor = vehicle.motor
    from aerorep.constants import G0

    return {
        "aerorep_version": __version__,
        "vehicle": vehicle.name,
        "revision": vehicle.revision,
        "input_file": os.path.basename(vehicle.source_file),
        "input_sha256": vehicle.source_sha256,
        "generated": timestamp.isoformat(),
        "length_m": vehicle.length,
        "reference_diameter_m": vehicle.reference_diameter,
        "reference_area_m2": vehicle.reference_area,
        "body_fineness": vehicle.body.fineness,
        "fin_sets": len(vehicle.fins),
        "dry_mass_kg": vehicle.dry.mass,
        "propellant_mass_kg": motor.propellant_mass,
        "liftoff_mass_kg": float(liftoff.mass[0]),
        "burnout_mass_kg": float(burnout.mass[0]),
        "mass_ratio": float(liftoff.mass[0] / burnout.mass[0]),
        "cg_liftoff_m": float(liftoff.cg[0]),
        "cg_burnout_m": float(burnout.cg[0]),
        "pitch_inertia_liftoff_kg_m2": float(liftoff.pitch_inertia[0]),
        "pitch_inertia_burnout_kg_m2": float(burnout.pitch_inertia[0]),
        "motor": motor.designation,
        "total_impulse_n_s": motor.total_impulse,
        "burn_time_s": motor.burn_time,
        "average_thrust_n": motor.average_thrust,
        "max_thrust_n": motor.max_thrust,
        "specific_impulse_s": motor.specific_impulse,
        "average_thrust_to_weight": motor.average_thrust / (float(liftoff.mass[0]) * G0),
        "max_thrust_to_weight": motor.max_thrust / (float(liftoff.mass[0]) * G0),
        "input_files": input_files(vehicle),
        "drag_law": drag_law_text(vehicle),
    }


def input_files(vehicle: Vehicle) -> list[dict]:
    """Every file the results depend on, with its SHA-256: the vehicle file, motor, drag table."""
    import hashlib

    files = [{"file": os.path.basename(vehicle.source_file), "sha256": vehicle.source_sha256}]
    extra = [vehicle.motor.source]
    if vehicle.drag is not None and vehicle.drag.kind == "table":
        extra.append(vehicle.drag.source)
    for path in extra:
        if path and os.path.isfile(path):
            with open(path, "rb") as handle:
                digest = hashlib.sha256(handle.read()).hexdigest()
            files.append({"file": os.path.basename(path), "sha256": digest})
    return files


def drag_law_text(vehicle: Vehicle) -> str:
    """What the vehicle file says of its drag, in words."""
    drag = vehicle.drag
    if drag is None:
        return "build-up from the geometry (section 'Drag')"
    if drag.kind == "fit":
        return (f"vehicle file's (14.2-17) fit: C_D = {drag.a:g} + {drag.c:g} M^8 (M < 1), "
                f"{drag.a_prime:g} + {drag.b_prime:g}/M (M >= 1)")
    return (f"vehicle file's table {os.path.basename(drag.source)}: {len(drag.mach)} points, "
            f"Mach {drag.mach[0]:g} to {drag.mach[-1]:g}")


REQUIREMENT_LABELS = {
    "static_margin_min": ("Static margin, minimum", "calibres"),
    "static_margin_max": ("Static margin, maximum", "calibres"),
    "rail_exit_speed_min": ("Rail-exit speed, minimum", "m/s"),
    "damping_ratio_min": ("Short-period damping ratio, minimum", ""),
    "max_dynamic_pressure": ("Dynamic pressure, maximum", "kPa"),
    "max_q_alpha": ("q·α, maximum", "kPa rad"),
}


def _requirements_table(checks: dict) -> Table:
    rows = []
    for key, c in checks.items():
        label, unit = REQUIREMENT_LABELS[key]
        scale = 1e-3 if unit.startswith("kPa") else 1.0
        value = "—" if c["value"] is None else fmt(c["value"] * scale, 4)
        rows.append((label, fmt(c["limit"] * scale, 4), value, unit, c["status"].upper(),
                     c["what"]))
    if not rows:
        rows.append(("(none)", "—", "—", "", "—", "the vehicle file sets no requirements"))
    caption = ("Requirements of the vehicle file judged against the flight: PASS, WARN (met "
               "within 10 % of the limit), FAIL, or NOT EVALUATED when the figure could not be "
               "computed.")
    return Table(caption, ("requirement", "limit", "value", "unit", "status", "judged on"),
                 tuple(rows))


def _dispersion_failures(summary: dict) -> tuple[str, str] | None:
    """("135 of 500 cases (27 %)", "95 % interval 23.2 to 31.1 %") of the dispersed flights
    failing a requirement, None without a dispersion."""
    dispersed = (summary.get("dispersion") or {}).get("requirement_failure")
    if not dispersed:
        return None
    lo, hi = dispersed["confidence_interval"]
    return (f"{dispersed['cases_failing']} of {summary['dispersion']['cases']} cases "
            f"({fmt(100 * dispersed['probability'], 3)} %)",
            f"{100 * dispersed['confidence']:.0f} % interval {fmt(100 * lo, 3)} to "
            f"{fmt(100 * hi, 3)} %")


def _automatic_checks(summary: dict) -> Table:
    """Checks every report makes, whatever the vehicle file asks: static stability along
    the flight, roll resonance, and whether the flight left the rail and reached apogee."""
    rows = []
    margin = (summary.get("static_margin_cal") or {}).get("min")
    if margin is not None:
        rows.append(("Static stability in flight", fmt(margin, 3) + " calibres minimum",
                     "PASS" if margin > 0 else "FAIL",
                     "neutral point behind the cg from rail exit to apogee (14.3-3)"))
    if margin is not None and CP_ERROR_KEY in summary:
        allowed = summary[CP_ERROR_KEY]
        required = ((summary.get("requirements") or {}).get("static_margin_min") or {}).get(
            "limit")
        floor = 0.0 if required is None else float(required)
        rows.append(("Static stability allowing for the CP error found in validation",
                     "not evaluated" if allowed is None else
                     fmt(allowed, 3) + " calibres minimum",
                     "—" if allowed is None else "PASS" if allowed > floor else
                     "FAIL" if allowed <= 0.0 else "WARN",
                     ("the margin less the largest aft CP error aerorep has shown against "
                      "the wind tunnel in the same Mach band, lowest from rail exit to "
                      "apogee (section 'Static stability'), "
                      + ("against 0" if required is None else
                         f"against the required minimum {fmt(floor, 3)} calibres")
                      + ("" if required is None else
                         "; WARN between 0 and that minimum")
                      + "; FAIL at 0 or less: with that error the vehicle may be unstable")))
    crossings = summary.get("roll_resonance")
    if crossings is None and summary.get("configurations"):
        crossings = [c for conf in summary["configurations"]
                     for c in conf.get("roll_resonance", [])]
    if crossings is not None:
        text = ("none" if not crossings else
                ", ".join(f"t = {c['time_s']:.3g} s at {c['altitude_m']:.4g} m"
                          + (f", q̄ {c['dynamic_pressure_pa'] / 1e3:.3g} kPa"
                             if c.get("dynamic_pressure_pa") is not None else "")
                          for c in crossings))
        rows.append(("Roll resonance (roll rate = pitch frequency)", text,
                     "WARN" if crossings else "PASS",
                     "passing through resonance can couple roll and pitch (14.3.3, Fig. 14.7)"))
    failing = _dispersion_failures(summary)
    if failing:
        cases = summary["dispersion"]["requirement_failure"]["cases_failing"]
        rows.append(("Requirements in the dispersed flights",
                     f"{failing[0]} fail one ({failing[1]})", "WARN" if cases else "PASS",
                     "the requirements above, judged on each dispersed flight (section "
                     "'Dispersion')"))
    status = summary.get("flight_status")
    if status is not None:
        rows.append(("Flight", {"apogee": "leaves the rail and reaches apogee",
                                "never_left_rail": "NEVER LEAVES THE RAIL",
                                "tumbled": "TUMBLES: the angle of attack passes 90° in flight "
                                           "and the flight is not followed further"}.get(
                                               status, status),
                     "PASS" if status == "apogee" else "FAIL", "section 'Flight'"))
    return Table("Checks aerorep makes on every vehicle", ("check", "result", "status", "note"),
                 tuple(rows) or (("(no flight)", "—", "—", ""),))


def _drag_loss_summary(results: Results) -> dict:
    from aerorep.results import zero_lift_drag_function
    from aerorep.studies.drag_loss import drag_loss_summary

    if results.drag_loss is None:
        return {}
    out = drag_loss_summary(results.vehicle, zero_lift_drag_function(results.vehicle),
                            losses=results.losses)
    return {k: v for k, v in out.items() if k not in ("mass_ratio",)}


def _vehicle_tables(vehicle: Vehicle) -> list:
    body = vehicle.body
    parts_rows = []
    for i, part in enumerate(body.parts):
        kind = part.kind
        shape = getattr(part, "shape", "")
        parameter = getattr(part, "parameter", None)
        if shape and parameter is not None:
            shape = f"{shape} ({fmt(parameter, 3)})"
        parts_rows.append((
            str(i + 1), kind, shape or "—", fmt(part.x_fore), fmt(part.length),
            fmt(2e3 * part.fore_radius), fmt(2e3 * part.aft_radius),
            fmt(part.wetted_area), fmt(part.volume * 1e3),
        ))
    tables: list = [Table(
        "Body parts, nose to tail",
        ("#", "part", "shape", "starts at [m]", "length [m]", "fore diameter [mm]",
         "aft diameter [mm]", "wetted area [m²]", "volume [L]"),
        tuple(parts_rows),
    )]
    overall = [
        ("Body length", fmt(body.length), "m"),
        ("Maximum diameter", fmt(body.max_diameter * 1e3), "mm"),
        ("Reference diameter d", fmt(vehicle.reference_diameter * 1e3), "mm"),
        ("Reference area S = π d²/4", fmt(vehicle.reference_area * 1e4), "cm²"),
        ("Body fineness ratio L/d", fmt(body.fineness, 3), ""),
        ("Body wetted area", fmt(body.wetted_area), "m²"),
        ("Body planform area", fmt(body.planform_area), "m²"),
        ("Body volume", fmt(body.volume * 1e3), "L"),
        ("Surface roughness", fmt(vehicle.surface_roughness * 1e6, 3), "µm"),
    ]
    tables.append(Table("Overall geometry", ("quantity", "value", "unit"), tuple(overall)))
    for i, fin in enumerate(vehicle.fins):
        rows = [
            ("Panels", str(fin.count), ""),
            ("Root chord c_r", fmt(fin.root_chord * 1e3), "mm"),
            ("Tip chord c_t", fmt(fin.tip_chord * 1e3), "mm"),
            ("Exposed span s", fmt(fin.span * 1e3), "mm"),
            ("Leading-edge offset (sweep)", fmt(fin.sweep * 1e3), "mm"),
            ("Leading-edge sweep angle", fmt(math.degrees(fin.leading_edge_sweep_angle), 3), "deg"),
            ("Mid-chord sweep angle", fmt(math.degrees(fin.midchord_sweep_angle), 3), "deg"),
            ("Root leading edge from nose tip", fmt(fin.leading_edge), "m"),
            ("Thickness, profile", f"{fmt(fin.thickness * 1e3, 3)} mm, "
                                   f"{fin.profile.replace('_', ' ')}", ""),
            ("Cant angle", fmt(math.degrees(fin.cant), 3), "deg"),
            ("Panel area (exposed)", fmt(fin.planform_area * 1e4), "cm²"),
            ("Aspect ratio 2s²/A (exposed pair)", fmt(fin.aspect_ratio, 3), ""),
            ("Taper ratio c_t/c_r", fmt(fin.taper_ratio, 3), ""),
            ("Mean aerodynamic chord", fmt(fin.mac_length * 1e3), "mm"),
            ("MAC leading edge from nose tip", fmt(fin.mac_leading_edge), "m"),
            ("MAC spanwise position from root", fmt(fin.mac_span_position * 1e3), "mm"),
            ("Thickness ratio t/MAC", fmt(fin.thickness_ratio, 3), ""),
            ("Body radius at root r, τ = r/(r+s)", f"{fmt(fin.body_radius * 1e3)} mm, "
                                               f"{fmt(fin.body_radius / fin.semispan, 3)}", ""),
            ("Wetted area, all panels", fmt(fin.wetted_area), "m²"),
        ]
        aft = max(fin.root_trailing_edge, fin.tip_trailing_edge) - body.length
        if aft > 1e-6:
            rows.append(("Aft of the base (the body length leaves it out)",
                         fmt(aft * 1e3, 3), "mm"))
        tables.append(Table(f"Fin set {i + 1}", ("quantity", "value", "unit"), tuple(rows)))
    return tables


def _side_view(vehicle: Vehicle, liftoff: MassProperties, burnout: MassProperties,
               x_np: float, design_mach: float) -> FigureData:
    px, pr = vehicle.body.profile(80)
    panels = []
    for fin in vehicle.fins:
        ox, oy = fin.outline()
        panels.extend(figures.fin_panels_projected(ox, oy, fin.count))
    markers = [
        (f"cg lift-off {liftoff.cg[0]:.3f} m", float(liftoff.cg[0]), "#1f3b57"),
        (f"cg burnout {burnout.cg[0]:.3f} m", float(burnout.cg[0]), "#b5523b"),
        (f"cp (neutral point) at M {design_mach:.3g}: {x_np:.3f} m", x_np, "#5a8f4e"),
    ]
    fig = figures.side_view(px, pr, panels, markers, vehicle.length)
    caption = (f"Side view to scale, {vehicle.length:.3f} m long. Fins drawn in the plane of the "
               "page solid, the others projected and lighter. Centre of mass at lift-off and at "
               "burnout, and the neutral point (cp at α → 0) at the design Mach number.")
    return FigureData("side-view", caption, figures.to_svg(fig))


def _mass_table(vehicle: Vehicle, liftoff: MassProperties, burnout: MassProperties) -> Table:
    prop = vehicle.propulsion
    grain = ("point mass on the axis (no grain size given)" if prop.grain_length is None else
             f"cylindrical grain {prop.grain_diameter * 1e3:.4g} mm × {prop.grain_length:.4g} m, "
             "radial burn")
    rows = (
        ("Mass", fmt(float(liftoff.mass[0])), fmt(float(burnout.mass[0])), "kg"),
        ("Centre of mass from nose tip", fmt(float(liftoff.cg[0])), fmt(float(burnout.cg[0])),
         "m"),
        ("Pitch inertia about the cm", fmt(float(liftoff.pitch_inertia[0])),
         fmt(float(burnout.pitch_inertia[0])), "kg m²"),
        ("Roll inertia", fmt(float(liftoff.roll_inertia[0])), fmt(float(burnout.roll_inertia[0])),
         "kg m²"),
        ("Propellant", fmt(float(liftoff.propellant_mass[0])),
         fmt(float(burnout.propellant_mass[0])), "kg"),
    )
    caption = (f"Mass properties at lift-off and at burnout. Dry mass {vehicle.dry.mass:.4g} kg "
               f"at {vehicle.dry.cg:.4g} m; propellant cg {prop.propellant_cg:.4g} m, modelled as "
               f"a {grain}; propellant consumed in proportion to the impulse delivered.")
    return Table(caption, ("quantity", "lift-off", "burnout", "unit"), rows)


def _mass_figure(mp: MassProperties, burn_time: float) -> FigureData:
    fig = figures.time_histories(mp.time, [
        ("mass [kg]", mp.mass),
        ("cg from nose [m]", mp.cg),
        ("I_yy about cm [kg m²]", mp.pitch_inertia),
        ("mass flow [kg/s]", mp.mass_flow),
    ], burn_time=burn_time)
    return FigureData("mass-history", "Mass, centre of mass, pitch moment of inertia and "
                      "propellant mass flow against time.", figures.to_svg(fig))


def _motor_table(vehicle: Vehicle) -> Table:
    motor = vehicle.motor
    prop = vehicle.propulsion
    rows = [
        ("Designation", motor.designation or "—", ""),
        ("Manufacturer", motor.manufacturer or "—", ""),
        ("Source", os.path.basename(motor.source) if motor.source else "—", ""),
        ("Total impulse", fmt(motor.total_impulse), "N s"),
        ("Burn time", fmt(motor.burn_time), "s"),
        ("Average thrust", fmt(motor.average_thrust), "N"),
        ("Maximum thrust", fmt(motor.max_thrust), "N"),
        ("Propellant mass", fmt(motor.propellant_mass), "kg"),
        ("Specific impulse I/(m_p g0)", fmt(motor.specific_impulse), "s"),
        ("Nozzle exit x_e from nose tip", fmt(prop.nozzle_exit), "m"),
        ("Thrust misalignment", fmt(math.degrees(prop.thrust_misalignment), 3), "deg"),
    ]
    return Table("Motor", ("quantity", "value", "unit"), tuple(rows))


def _thrust_figure(vehicle: Vehicle) -> FigureData:
    motor = vehicle.motor
    t = np.union1d(np.linspace(0, motor.burn_time * 1.05, 400), motor.time)
    fig = figures.thrust_curve(t, motor.thrust_at(t), motor.average_thrust,
                               motor.designation or "thrust")
    return FigureData("thrust", f"Thrust curve of the {motor.designation or 'motor'}: "
                      f"{fmt(motor.total_impulse, 5)} N s in {fmt(motor.burn_time, 3)} s.",
                      figures.to_svg(fig))


def atmosphere_top(site: float, apogee: float | None) -> float:
    """Top of the atmosphere section's figure and table [m]: 100 km, or for a flight that
    stays low twice its apogee above sea level, at least 20 km (the tropopause and the
    layer above it in view)."""
    if apogee is None or not math.isfinite(apogee):
        return 100_000.0
    return float(min(100_000.0, max(20_000.0, 2.0 * (site + apogee))))


def _atmosphere(vehicle: Vehicle, apogee: float | None = None) -> list:
    site = vehicle.launch.site_altitude
    top = atmosphere_top(site, apogee)
    altitudes = np.linspace(max(site, 0.0), top, 301)
    state = us1976(altitudes)
    fig = figures.atmosphere_profile(altitudes / 1e3, state.temperature, state.pressure,
                                     state.density, state.speed_of_sound)
    marks = [site] + [h for h in (1_000, 5_000, 11_000, 20_000, 32_000, 50_000, 80_000)
                      if site < h <= top]
    table_state = us1976(np.array(marks, dtype=float))
    rows = tuple(
        (fmt(h / 1e3, 4), fmt(t, 5), fmt(p, 5), fmt(rho, 5), fmt(a, 5), fmt(mu * 1e5, 5))
        for h, t, p, rho, a, mu in zip(marks, table_state.temperature, table_state.pressure,
                                       table_state.density, table_state.speed_of_sound,
                                       table_state.dynamic_viscosity)
    )
    table = Table("U.S. Standard Atmosphere 1976 at the launch site and at selected "
                  "geometric altitudes (its layer bases, 11, 20 and 32 km, are geopotential)",
                  ("altitude [km]", "T [K]", "p [Pa]", "ρ [kg/m³]", "a [m/s]", "μ [10⁻⁵ Pa s]"),
                  rows)
    wind = vehicle.environment.wind
    if wind.profile_altitude is None:
        wind_text = (f"constant {wind.speed:.3g} m/s from {math.degrees(wind.direction):.0f}° "
                     "(clockwise from north)")
    else:
        wind_text = (f"profile of {len(wind.profile_altitude)} points, up to "
                     f"{float(np.max(wind.profile_speed)):.3g} m/s")
    figure = FigureData("atmosphere", "U.S. Standard Atmosphere 1976 from the launch site to "
                        f"{top / 1e3:.3g} km.",
                        figures.to_svg(fig))
    return [table, figure, Row("Wind", wind_text)]
