"""The drag build-up over Mach 0 to 6: every component of 14.2.2 kept and summed.

Columns of :attr:`DragBreakdown.frame` (all on the reference area S = pi d^2/4):

=============================  ===============================================================
``mach``, ``reynolds_per_metre``, ``alpha``  the inputs, one row per Mach number
``CD_friction_body``           body skin friction x form factor x S_wet/S
``CD_friction_fins_j``         fin set j skin friction x form factor x S_wet/S
``CD_wave_nose``               nose wave drag (14.2-11) or tangent-cone, transonic rise
``CD_wave_shoulder_i``         wave drag of the widening transition, body part i
``CD_wave_fins_j``             fin set j thickness wave drag (14.2-12), transonic rise
``CD_pressure_boattail_i``     pressure drag of the boattail at body part i
``CD_pressure_fins_j``         fin set j leading- and trailing-edge (bluntness) drag
``CD_base``                    base drag (power off, or on with ``power_on``)
``CD_induced``                 drag due to lift, C_N sin(alpha) (14.2-16)
``CD_friction`` ``CD_wave`` ``CD_pressure``   the sums of their per-component columns
``CD``                         CD_friction + CD_wave + CD_pressure + CD_base + CD_induced
``CD0``                        CD - CD_induced (zero-lift drag)
``CD_forebody``                CD0 - CD_base (what a sting-mounted tunnel model measures)
``CD_fins``                    subtotal of all fin columns (friction + wave + pressure):
                               it OVERLAPS the three sums and is not added again
=============================  ===============================================================

Only CD_friction, CD_wave, CD_pressure, CD_base and CD_induced add up to CD; each of the
first three is the sum of the columns that start with its name and an underscore.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from aerorep.aero.drag import base as base_drag
from aerorep.aero.drag import fins as fin_drag
from aerorep.aero.drag import forebody, friction, induced, transonic
from aerorep.atmosphere import us1976
from aerorep.constants import TRANSITION_REYNOLDS
from aerorep.errors import InputError
from aerorep.vehicle.model import Vehicle

#: Highest Mach number of the build-up [-].
MAX_MACH = 6.0
#: Below this Mach number the default (atmosphere) Reynolds number is held at its value
#: here, so that friction stays finite at M = 0 [-].
MIN_REYNOLDS_MACH = 0.05
#: The columns that add up to CD.
SUM_COLUMNS = ("CD_friction", "CD_wave", "CD_pressure", "CD_base", "CD_induced")


@dataclass(frozen=True, slots=True, eq=False)
class DragBreakdown:
    """Drag coefficients over Mach with every component kept.

    Attributes
    ----------
    frame : pandas.DataFrame
        One row per Mach number (and Reynolds number), columns in the module table.
    components : tuple of (name, label, method)
        Each per-component column, what it is and the method and equation, for the
        report's methods appendix.
    power_on : bool
        Whether the base drag is the powered one.
    transition_reynolds : float
        Transition Reynolds number used [-] (0: turbulent from the nose).
    """

    frame: pd.DataFrame
    components: tuple[tuple[str, str, str], ...]
    power_on: bool = False
    transition_reynolds: float = TRANSITION_REYNOLDS

    @property
    def cd(self) -> np.ndarray:
        """Total drag coefficient [-]."""
        return self.frame["CD"].to_numpy()


def _check_mach(mach) -> np.ndarray:
    m = np.asarray(mach, dtype=float)
    if m.size == 0 or not np.all(np.isfinite(m)) or m.min() < 0.0 or m.max() > MAX_MACH:
        raise InputError("Mach numbers must be finite, from 0 to 6", key="mach",
                         expected="an array of Mach numbers 0 to 6")
    return m


def default_reynolds_per_metre(vehicle: Vehicle, mach) -> np.ndarray:
    """rho M a / mu [1/m] of US 1976 at the launch-site altitude (M held >= 0.05)."""
    air = us1976(vehicle.launch.site_altitude)
    m = np.maximum(np.asarray(mach, dtype=float), MIN_REYNOLDS_MACH)
    return float(air.density) * m * float(air.speed_of_sound) / float(air.dynamic_viscosity)


def _normal_force(vehicle: Vehicle, mach: np.ndarray, alpha: np.ndarray) -> np.ndarray:
    from aerorep.aero.buildup import build_coefficients

    table = build_coefficients(vehicle, np.unique(mach), np.unique(alpha)).frame
    keyed = table.set_index(["mach", "alpha"])["CN"]
    index = pd.MultiIndex.from_arrays([mach, alpha])
    return keyed.reindex(index).to_numpy()


def drag_coefficients(vehicle: Vehicle, mach, reynolds_per_metre=None, *, alpha=0.0, cn=None,
                      power_on: bool = False,
                      transition_reynolds: float = TRANSITION_REYNOLDS) -> DragBreakdown:
    """Drag build-up of ``vehicle`` at Mach numbers ``mach``.

    Parameters
    ----------
    vehicle : Vehicle
    mach : array_like
        Mach numbers [-], 0 to 6, any shape (flattened, in order, into the frame's rows).
    reynolds_per_metre : array_like, optional
        Unit Reynolds number rho V / mu [1/m], broadcastable with ``mach`` (e.g. a column
        against a row for a Mach x Reynolds grid). None: US 1976 at the launch site's
        altitude at V = M a (held at its M = 0.05 value below that).
    alpha : float or array_like
        Angle of attack [rad], broadcastable; only the drag due to lift depends on it.
    cn : array_like, optional
        Normal-force coefficient C_N(alpha) on S [-], broadcastable; None: taken from
        :func:`aerorep.aero.buildup.build_coefficients` where alpha != 0.
    power_on : bool
        Base drag with the jet filling the nozzle exit (``vehicle.propulsion``'s
        ``nozzle_exit_diameter``; 0.5 of the base diameter when not given).
    transition_reynolds : float
        Boundary-layer transition Reynolds number [-], default the chapter's 1e6; 0 for a
        turbulent layer from the nose (transition fixed by grit).

    Returns
    -------
    DragBreakdown
        See the module notes for the columns and which add up to CD.
    """
    m = _check_mach(mach)
    if reynolds_per_metre is None:
        re_m = default_reynolds_per_metre(vehicle, m)
    else:
        re_m = np.asarray(reynolds_per_metre, dtype=float)
        if not np.all(np.isfinite(re_m)) or np.any(re_m < 0.0):
            raise InputError("Reynolds numbers per metre must be finite and >= 0",
                             key="reynolds_per_metre")
    m, re_m, a = (np.ravel(v) for v in np.broadcast_arrays(m, re_m, np.asarray(alpha, float)))
    m = np.ascontiguousarray(m)
    s_ref = vehicle.reference_area
    body = vehicle.body
    k_s = vehicle.surface_roughness
    cols: dict[str, np.ndarray] = {"mach": m, "reynolds_per_metre": re_m, "alpha": a}
    comps: list[tuple[str, str, str]] = []

    # friction -------------------------------------------------------------------------
    cf_body = friction.skin_friction_coefficient(re_m * body.length, m, body.length, k_s,
                                                 transition_reynolds)
    ff_body = friction.body_form_factor_hoerner(body.fineness)
    cols["CD_friction_body"] = cf_body * ff_body * body.wetted_area / s_ref
    friction_method = ("flat plate (14.2-13)/(14.2-14) mixed at Re_tr (Prandtl), Van Driest II "
                       "(White-Christoph) compressibility, Schlichting sand-grain floor")
    comps.append(("CD_friction_body", "body skin friction",
                  friction_method + "; Hoerner body form factor"))
    fin_cf = []
    for j, fin in enumerate(vehicle.fins):
        c = fin.mac_length
        cf = friction.skin_friction_coefficient(re_m * c, m, c, k_s, transition_reynolds)
        fin_cf.append(cf)
        ff = friction.fin_form_factor_hoerner(fin.thickness_ratio)
        cols[f"CD_friction_fins_{j}"] = cf * ff * fin.wetted_area / s_ref
        comps.append((f"CD_friction_fins_{j}", f"fin set {j + 1} skin friction",
                      friction_method + "; Hoerner section form factor"))

    # body pressure and wave drag -----------------------------------------------------
    m_dd, m_s = transonic.BODY_DRAG_DIVERGENCE_MACH, transonic.BODY_SUPERSONIC_MACH
    nose = body.nose
    if nose is not None:
        cols["CD_wave_nose"] = transonic.bridged_through_sonic(
            lambda x: forebody.nose_wave_drag(nose, x, s_ref),
            forebody.sonic_pressure_drag_hoerner(nose, s_ref), m, m_dd, m_s)
        method = ("(14.2-11) Bonney" if nose.shape == "conical"
                  else "tangent-cone, Taylor-Maccoll cone pressures")
        comps.append(("CD_wave_nose", f"{nose.shape} nose wave drag",
                      method + "; Hoerner sonic cone drag (tangent-cone) at M 1, monotone "
                      "Hermite bridge M 0.8 - 1 - 1.2"))
    base_radius = body.parts[-1].aft_radius
    base_area = math.pi * base_radius ** 2
    if base_area > 0.0:
        low = base_drag.base_drag_subsonic_hoerner(cols["CD_friction_body"] * s_ref / base_area)
    else:
        low = np.full_like(m, 0.12)
    cb = base_drag.base_drag_coefficient(m, low)
    for kind, idx, length, r_f, r_a in forebody.merged_transitions(body.parts):
        i = idx[0]
        if kind == "shoulder":
            part = body.parts[i]
            name = f"CD_wave_shoulder_{i}"
            cols[name] = transonic.bridged_through_sonic(
                lambda x, p=part: forebody.tangent_cone_wave_drag(p, x, s_ref),
                forebody.sonic_pressure_drag_hoerner(part, s_ref), m, m_dd, m_s)
            comps.append((name, f"shoulder (body part {i + 1}) wave drag",
                          "tangent-cone, Taylor-Maccoll; Hoerner sonic value, transonic "
                          "bridge"))
        else:
            name = f"CD_pressure_boattail_{i}"
            cols[name] = forebody.boattail_pressure_drag_hoerner(cb, length, r_f, r_a, s_ref)
            lip = " (with the lip behind it)" if len(idx) > 1 else ""
            comps.append((name, f"boattail (body part {i + 1}){lip} pressure drag",
                          "base-drag scaling of Hoerner's boattail data (OpenRocket)"))

    # fins -----------------------------------------------------------------------------
    for j, fin in enumerate(vehicle.fins):
        fm_dd = transonic.drag_divergence_mach_korn(fin.thickness_ratio,
                                                    fin.midchord_sweep_angle)
        fm_s = transonic.fin_supersonic_start_mach(fin.leading_edge_sweep_angle)
        cols[f"CD_wave_fins_{j}"] = transonic.bridged(
            lambda x, f=fin: fin_drag.fin_thickness_wave_drag(f, x, s_ref), m, fm_dd, fm_s)
        comps.append((f"CD_wave_fins_{j}", f"fin set {j + 1} thickness wave drag ({fin.profile})",
                      "(14.2-12) Ackeret, simple sweep; Korn M_dd, transonic bridge"))
        if fin.profile == "rounded":
            edge = transonic.bridged(
                lambda x, f=fin: fin_drag.fin_leading_edge_drag(f, x, s_ref), m, fm_dd, fm_s)
        else:
            edge = fin_drag.fin_leading_edge_drag(fin, m, s_ref)
        edge = edge + fin_drag.fin_trailing_edge_drag(fin, m, fin_cf[j], s_ref)
        cols[f"CD_pressure_fins_{j}"] = edge
        comps.append((f"CD_pressure_fins_{j}", f"fin set {j + 1} leading/trailing-edge drag",
                      "Hoerner blunt-edge and 2-D base drag, independence principle"))

    # base and induced -------------------------------------------------------------------
    method = "Hoerner ch. 3 eq. 27 to M^8 rise, 0.25/M (Fleeman)"
    if power_on:
        de = getattr(vehicle.propulsion, "nozzle_exit_diameter", None)
        share = base_drag.power_on_base_fraction(2.0 * base_radius, de)
        method += ("; the jet's area removed (nozzle exit "
                   + (f"{de * 1e3:.4g} mm" if de is not None else
                      f"assumed {base_drag.DEFAULT_NOZZLE_FRACTION:g} of the base diameter")
                   + ")")
    else:
        share = 1.0
    cols["CD_base"] = cb * share * base_area / s_ref
    comps.append(("CD_base", "base drag" + (" (power on)" if power_on else " (power off)"),
                  method))
    if cn is not None:
        cn_arr = np.ravel(np.broadcast_to(np.asarray(cn, dtype=float), m.shape))
    elif np.any(a != 0.0):
        cn_arr = _normal_force(vehicle, m, a)
    else:
        cn_arr = np.zeros_like(m)
    cols["CD_induced"] = induced.induced_drag_normal_force(cn_arr, a)
    comps.append(("CD_induced", "drag due to lift", "C_N sin(alpha) (14.2-16)"))

    names = list(cols)
    for total in ("CD_friction", "CD_wave", "CD_pressure"):
        parts = [cols[n] for n in names if n.startswith(total + "_")]
        cols[total] = np.sum(parts, axis=0) if parts else np.zeros_like(m)
    cols["CD"] = sum(cols[n] for n in SUM_COLUMNS)
    cols["CD0"] = cols["CD"] - cols["CD_induced"]
    cols["CD_forebody"] = cols["CD0"] - cols["CD_base"]
    fin_parts = [cols[n] for n in names if "_fins_" in n]
    cols["CD_fins"] = np.sum(fin_parts, axis=0) if fin_parts else np.zeros_like(m)
    return DragBreakdown(frame=pd.DataFrame(cols), components=tuple(comps), power_on=power_on,
                         transition_reynolds=transition_reynolds)
