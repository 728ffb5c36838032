"""The report's appendices: methods and equations (generated from the code's own
citations), nomenclature, validation status, data tables."""

from __future__ import annotations

import importlib
import inspect
import json
import re
from functools import cache

import numpy as np

from aerorep.report.context_types import Table, fmt
from aerorep.validation.status import STATUS_FILE

#: The modules whose methods the report uses, in the order of the report.
METHOD_MODULES = (
    ("Atmosphere", "aerorep.atmosphere"),
    ("Geometry", "aerorep.vehicle.geometry"),
    ("Mass properties", "aerorep.vehicle.mass"),
    ("Motor", "aerorep.vehicle.motor"),
    ("Body normal force", "aerorep.aero.body"),
    ("Body, supersonic", "aerorep.aero.body_shock_expansion"),
    ("Boattail, supersonic", "aerorep.aero.body_boattail"),
    ("Fins", "aerorep.aero.fins"),
    ("Interference", "aerorep.aero.interference"),
    ("Downwash of fin sets on those behind", "aerorep.aero.downwash"),
    ("Pitch damping", "aerorep.aero.damping"),
    ("Roll", "aerorep.aero.roll"),
    ("Skin friction", "aerorep.aero.drag.friction"),
    ("Nose, shoulder and boattail drag", "aerorep.aero.drag.forebody"),
    ("Fin drag", "aerorep.aero.drag.fins"),
    ("Base drag", "aerorep.aero.drag.base"),
    ("Transonic drag rise", "aerorep.aero.drag.transonic"),
    ("Drag due to lift", "aerorep.aero.drag.induced"),
    ("Drag law fit", "aerorep.aero.drag.fit"),
    ("Flight", "aerorep.flight.trajectory"),
    ("Static margin", "aerorep.stability.static"),
    ("Short-period motion", "aerorep.stability.short_period"),
    ("Roll resonance", "aerorep.stability.roll_resonance"),
    ("Drag losses", "aerorep.studies.drag_loss"),
    ("Optimum thrust programme", "aerorep.studies.goddard"),
)

#: Open methods and sources recognised in the docstrings (name as printed, pattern).
SOURCES = (
    ("Barrowman", r"Barrowman"), ("Helmbold–Diederich", r"Diederich|Helmbold"),
    ("Ackeret", r"Ackeret"), ("Busemann", r"Busemann"),
    ("Brown (reverse-flow theorem, NACA Report 986)", r"NACA Report 986"),
    ("Evvard (NACA Report 951)", r"Evvard"),
    ("Puckett & Stewart, Stewart (delta wings)", r"Puckett"),
    ("NACA Report 1307 (Pitts, Nielsen, Kaattari)", r"NACA Report 1307|NACA 1307"),
    ("Adams & Dugan (slender wings in roll, NACA Report 1088)", r"NACA Report 1088"),
    ("Spreiter (NACA Report 962)", r"NACA Report 962"),
    ("NACA TN 3527 (Syvertson & Dennis)", r"TN 3527|Syvertson"),
    ("Washington & Pettis", r"Washington"), ("Allen & Perkins", r"Allen & Perkins|Allen and Perkins"),
    ("Kelly (impulsive-flow analogy)", r"Kelly 1954|Kelly,"),
    ("Spreiter & Sacks (vortex roll-up)", r"Spreiter and Sacks|Spreiter & Sacks"),
    ("Scully (vortex core)", r"Scully"),
    ("Jorgensen (NASA TR R-474, TN D-6996)", r"Jorgensen"), ("Hoerner", r"Hoerner"),
    ("Van Driest", r"Van Driest"), ("White & Christoph", r"Christoph"), ("Eckert", r"Eckert"),
    ("Schlichting", r"Schlichting"), ("Taylor–Maccoll", r"Taylor.Maccoll"),
    ("Fleeman", r"Fleeman"), ("Korn", r"\bKorn\b"), ("MIL-HDBK-762", r"MIL-HDBK-762"),
    ("DATCOM", r"DATCOM"), ("Niskanen (OpenRocket)", r"Niskanen"),
    ("Prandtl–Glauert", r"Prandtl.Glauert"), ("U.S. Standard Atmosphere 1976", r"1976"),
    ("Crowell (nose shapes)", r"Crowell"), ("Bryson & Ho", r"Bryson"),
    ("COPS (Dolan, Moré & Munson)", r"COPS"), ("python-control", r"python-control"),
    ("IPOPT / CasADi", r"IPOPT|casadi|CasADi"),
)

_EQUATION = re.compile(r"\(14\.\d(?:\.\d)?(?:-\d+[a-z]?(?:,\s?[a-z])?)?\)")


@cache
def _module_citations(module_name: str) -> tuple[str, tuple[str, ...], tuple[str, ...]]:
    module = importlib.import_module(module_name)
    doc = inspect.getdoc(module) or ""
    title = doc.split("\n\n")[0].replace("\n", " ").strip()
    source = inspect.getsource(module)
    equations = sorted(set(_EQUATION.findall(source)),
                       key=lambda e: [int(x) if x.isdigit() else x for x in re.findall(r"\d+|[a-z]", e)])
    found = tuple(name for name, pattern in SOURCES if re.search(pattern, source))
    return title, tuple(equations), found


def methods_table() -> Table:
    """Each method module: what it computes, the chapter's equations and the open methods it
    cites (collected from the module's own source and docstrings)."""
    rows = []
    for label, name in METHOD_MODULES:
        title, equations, found = _module_citations(name)
        rows.append((label, title, ", ".join(equations) or "—", "; ".join(found) or "—",
                     name))
    return Table("Methods used, with the chapter's equations and the open methods each module "
                 "cites (read from aerorep's source; the docstring of each function gives the "
                 "exact equation, its units and validity)",
                 ("topic", "what it computes", "chapter equations", "open methods", "module"),
                 tuple(rows))


NOMENCLATURE = (
    ("a", "speed of sound", "m/s"), ("a, c, a', b'", "coefficients of the drag law (14.2-17)", "-"),
    ("C_A, C_D, C_D0", "axial force, drag, zero-lift drag coefficients on S", "-"),
    ("C_N, C_Nα", "normal-force coefficient on S and its slope", "-, 1/rad"),
    ("C_m, C_mα", "pitching-moment coefficient on S d and its slope", "-, 1/rad"),
    ("C_mq, C_mα̇", "pitch-damping derivatives per q d/(2V), α̇ d/(2V)", "1/rad"),
    ("C_lδ, C_lp", "roll forcing per radian of cant, roll damping per p d/(2V)", "1/rad"),
    ("c1, c2", "damping and stiffness of the short-period motion (14.3-9)", "N m s, N m"),
    ("d, S", "reference diameter and area π d²/4", "m, m²"),
    ("I, İ", "pitch moment of inertia about the cm and its rate", "kg m², kg m²/s"),
    ("K", "drag parameter S/(M0 g0) (14.4-2)", "m²/MN"),
    ("K_W(B), K_B(W)", "body-on-fin and fin-on-body interference factors (NACA 1307)", "-"),
    ("M", "Mach number", "-"), ("M0, Λ", "lift-off mass, mass ratio M0/M_bo", "kg, -"),
    ("ṁ", "propellant mass flow", "kg/s"), ("p, q", "roll and pitch rates", "rad/s"),
    ("q̄", "dynamic pressure ρ V²/2", "Pa"),
    ("r, s, b, τ", ("body radius at the fins, exposed fin span (root to tip), semispan from "
                   "the axis b = r + s, τ = r/b"), "m, m, m, -"),
    ("x_cp, x_np, x_cg, x_e", ("centre of pressure, neutral point (cp at α → 0), centre of "
                              "mass, nozzle exit, from the nose tip"), "m"),
    ("α, γ, θ", "angle of attack, flight-path angle, pitch attitude", "rad (deg in the report)"),
    ("ζ, ω_n", "damping ratio and natural frequency of the short-period mode (14.3-8)",
     "-, rad/s"),
    ("ψ0", "initial thrust-to-weight ratio", "-"),
)


def nomenclature_table() -> Table:
    return Table("Symbols used in this report", ("symbol", "meaning", "unit"), NOMENCLATURE)




def validation_status_table() -> Table | None:
    """The validation status of each method (cases, worst error), from the status file
    ``aerorep validate --status`` writes into the package (None if it is missing)."""
    if not STATUS_FILE.is_file():
        return None
    data = json.loads(STATUS_FILE.read_text(encoding="utf-8"))
    rows = tuple((_breakable(r["case"]), _breakable(r["comparison"]), r["status"])
                 + _worst_and_ratio(r.get("worst"))
                 + (r.get("note", ""),) for r in data["comparisons"])
    return Table(f"Validation status of the methods ({data['generated_by']}; known gaps are "
                 "comparisons that do not yet meet their allowance, with the numbers; a pass "
                 "has every point within its allowance, which may hold an absolute part such "
                 "as the tunnel's zero reading. The Alpha III cases check the OpenRocket "
                 "method set against OpenRocket's own values, a verification, not a "
                 "measurement)",
                 ("case", "comparison", "status", "largest error", "error / allowance",
                  "note"), rows)


def _breakable(name: str) -> str:
    """An identifier with a zero-width space after each "_" and "-": a narrow column breaks
    it there ("cl_subsonic_/transonic"), not inside a word ("transoni/c")."""
    return name.replace("_", "_\u200b").replace("-", "-\u200b")


def _worst_and_ratio(text: str | None) -> tuple[str, str]:
    """The status file's "worst" text as (largest error, largest error / allowance)."""
    if not text:
        return "—", "—"
    worst, _, ratio = text.partition("; largest error / allowance ")
    return worst.replace(" from the nose tip", "").strip(), ratio.strip() or "—"


def data_table(results) -> Table:
    """C_N_alpha, x_np, damping and C_D0 (power off/on) against Mach."""
    slopes = results.coefficients.slopes()
    mach = slopes["mach"].to_numpy()
    picks = sorted(set(np.round(np.linspace(mach.min(), mach.max(), 16), 2)))
    drag = results.drag
    rows = []
    for m in picks:
        i = int(np.argmin(np.abs(mach - m)))
        row = slopes.iloc[i]
        cells = [fmt(row["mach"], 3), fmt(row["CN_alpha"], 4), fmt(row["x_np"], 4),
                 fmt(row["Cm_alpha"], 4), fmt(row["Cm_damping"], 4), fmt(row["Cl_p"], 3)]
        if drag is not None:
            j = int(np.argmin(np.abs(drag.mach - row["mach"])))
            cells += [fmt(drag.power_off.frame["CD0"].iloc[j], 3),
                      fmt(drag.power_on.frame["CD0"].iloc[j], 3)]
        rows.append(tuple(cells))
    header = ("Mach", "C_Nα [1/rad]", "x_np [m]", "C_mα [1/rad]", "C_mq + C_mα̇", "C_lp")
    if drag is not None:
        header += ("C_D0 power off", "C_D0 power on")
    return Table(f"Coefficients at α → 0 against Mach (moments about x_ref = "
                 f"{results.coefficients.x_ref:.4g} m; every row and α in coefficients.csv)",
                 header, tuple(rows))
