"""Pressure and wave drag of the body: nose, shoulders and boattails.

Methods
-------
- conical nose, M > 1: Bonney's fit (14.2-11),
  C_D,wave = (0.083 + 0.096 / M^2) (theta / 10 deg)^1.69 on the cone's base area;
- any other nose shape of :data:`aerorep.vehicle.geometry.NOSE_SHAPES`, and shoulders
  (transitions that widen), M > 1: the tangent-cone method (each station carries the
  surface pressure of the cone tangent to it; e.g. J. D. Anderson, Hypersonic and
  High-Temperature Gas Dynamics, 2nd ed., 2006, ch. 6, approximate methods, and
  NACA TN 3527's tangent-body construction), with the cone pressures of the exact
  Taylor-Maccoll solution (:func:`aerorep.aero.body_shock_expansion.cone_pressure_ratio`,
  tabulated once over Mach 1.1 to 6 and 0 to 90 deg and interpolated bilinearly). Where
  the tangent cone's shock is detached (blunt tips, the vertical tip of elliptical, power
  and Haack noses) the pressure coefficient is taken linearly in the angle from the
  largest attached cone's up to the stagnation value behind a normal shock at 90 deg
  (an aerorep bridge; it acts only on the few per cent of the frontal area nearest the
  tip). The tangent-cone method neglects the expansion along a curved profile, so it
  reads high on ogives at low supersonic Mach numbers (within about 10-20 % of
  second-order shock-expansion at M f_n >~ 2);
- noses and shoulders at Mach 1: Hoerner's sonic cone drag (Fluid-Dynamic Drag, 1965,
  ch. 16, pp. 16-18 to 16-20, as used by Niskanen, OpenRocket technical documentation,
  2013, eq. B.6), C_D(M = 1) = sin(epsilon) on the base area of a cone of half-angle
  epsilon, taken in tangent-cone form: each station carries the sonic pressure
  coefficient sin(delta(x)) of its tangent cone, C_D = (1/S) integral sin(delta) dS/dx dx
  (:func:`sonic_pressure_drag_hoerner`; exact for a cone, and for other shapes the
  same local-cone assumption as the supersonic branch). It fixes the value at M = 1 of the
  transonic bridge (:func:`aerorep.aero.drag.transonic.bridged_through_sonic`);
- boattails, every Mach number: the base-drag scaling of Hoerner's boattail data as used
  by OpenRocket (S. Niskanen, OpenRocket technical documentation, 2013, "boattail
  pressure drag"): C_D = C_D,base(M) (A_fore - A_aft)/S phi(gamma), gamma = length /
  (d_fore - d_aft), phi = 1 for gamma < 1, (3 - gamma)/2 for 1 to 3, 0 beyond. A short
  flare directly behind a boattail (rising more steeply than 45 deg, a "reflexed lip")
  lies in the boattail's separated wake and is merged into it: the pair is one boattail
  from the first fore diameter to the last aft diameter;
- subsonic pressure drag of pointed, smooth noses and shoulders is taken as zero
  (d'Alembert; their viscous pressure drag is in the body form factor); the transonic
  rise is added by :mod:`aerorep.aero.drag.transonic`.

Pressure coefficients use gamma = 1.4.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from aerorep.aero.body_shock_expansion import (
    ShockExpansionNotApplicable,
    cone_pressure_ratio,
    cone_tables,
)
from aerorep.constants import GAMMA_AIR
from aerorep.errors import InputError
from aerorep.vehicle.geometry import BodyPart, Nose, Transition

_G = GAMMA_AIR
#: Mach nodes of the tabulated cone pressures [-].
CONE_TABLE_MACH = np.concatenate((np.linspace(1.1, 2.0, 10), np.linspace(2.25, 4.0, 8),
                                  np.linspace(4.5, 6.0, 4)))
#: Half-angle nodes of the tabulated cone pressures [deg].
CONE_TABLE_DEG = np.arange(0.0, 90.01, 1.0)
#: Quadrature points on a nose or shoulder (Gauss-Legendre in u, x = L u^2) [-].
_NODES = 24
_GL_U, _GL_W = np.polynomial.legendre.leggauss(_NODES)
_GL_U = 0.5 * (_GL_U + 1.0)
_GL_W = 0.5 * _GL_W
#: Slope above which a flare behind a boattail is a lip in its wake (45 deg) [-].
LIP_SLOPE = 1.0


def stagnation_pressure_coefficient(mach) -> np.ndarray:
    """Pressure coefficient at a stagnation point [-], gamma = 1.4.

    Isentropic below Mach 1, C_p0 = ((1 + 0.2 M^2)^3.5 - 1)/(0.7 M^2) (1 at M = 0); behind
    a normal shock above (Rayleigh pitot formula, NACA Report 1135, eq. 100). Continuous
    at M = 1 (1.276). Hoerner (Fluid-Dynamic Drag, ch. 3) uses it to scale blunt-face drag.
    """
    m = np.maximum(np.asarray(mach, dtype=float), 1e-6)
    m2 = m * m
    sub = ((1.0 + 0.5 * (_G - 1.0) * m2) ** (_G / (_G - 1.0)) - 1.0) / (0.5 * _G * m2)
    ms = np.maximum(m2, 1.0)
    pitot = (((_G + 1.0) ** 2 * ms / (4.0 * _G * ms - 2.0 * (_G - 1.0))) ** (_G / (_G - 1.0))
             * (1.0 - _G + 2.0 * _G * ms) / (_G + 1.0))
    sup = (pitot - 1.0) / (0.5 * _G * ms)
    return np.where(m2 < 1.0, sub, sup)


def cone_wave_drag_bonney(mach, half_angle) -> np.ndarray:
    """Wave drag of a conical forebody on its base area, (14.2-11) (Bonney).

    Parameters
    ----------
    mach : array_like
        Mach number [-], > 1 (about 1.5 to 6 for the fit).
    half_angle : float
        Cone half-angle theta [rad], about 5 to 25 deg.

    Returns
    -------
    ndarray
        C_D,wave = (0.083 + 0.096/M^2)(theta/0.1745)^1.69 [-]; 0 where M <= 1.
    """
    m = np.asarray(mach, dtype=float)
    value = (0.083 + 0.096 / np.maximum(m, 1.0) ** 2) * (half_angle / 0.1745) ** 1.69
    return np.where(m > 1.0, value, 0.0)


@functools.lru_cache(maxsize=1)
def _cone_table() -> np.ndarray:
    """C_p(M, theta) on CONE_TABLE_MACH x CONE_TABLE_DEG, detached cones bridged (cached)."""
    cone_tables(CONE_TABLE_MACH)  # every Mach number's Taylor-Maccoll sweep in one integration
    table = np.empty((CONE_TABLE_MACH.size, CONE_TABLE_DEG.size))
    for i, m in enumerate(CONE_TABLE_MACH):
        q = 0.5 * _G * m * m
        stag = float(stagnation_pressure_coefficient(m))
        last = -1
        for j, deg in enumerate(CONE_TABLE_DEG):
            try:
                table[i, j] = (cone_pressure_ratio(float(m), math.radians(deg)) - 1.0) / q
                last = j
            except ShockExpansionNotApplicable:
                break
        top = CONE_TABLE_DEG[last]
        rest = CONE_TABLE_DEG[last + 1:]
        table[i, last + 1:] = table[i, last] + (stag - table[i, last]) * (rest - top) / (90.0 - top)
    return table


def cone_pressure_coefficient_taylor_maccoll(mach, half_angle) -> np.ndarray:
    """Surface pressure coefficient of a cone at zero incidence, tabulated Taylor-Maccoll.

    Parameters
    ----------
    mach : array_like
        Mach number [-]; held at 1.1 below and 6 above the table.
    half_angle : array_like
        Cone half-angle [rad], 0 to pi/2, broadcastable to ``mach``; beyond the largest
        attached cone the bridge to the normal-shock stagnation value (module notes).

    Returns
    -------
    ndarray
        C_p = (p_c/p - 1)/(gamma M^2 / 2) [-], bilinear in (M, theta); within 1e-3 of
        :func:`aerorep.aero.body_shock_expansion.cone_pressure_ratio` on the nodes.
    """
    table = _cone_table()
    m = np.clip(np.asarray(mach, dtype=float), CONE_TABLE_MACH[0], CONE_TABLE_MACH[-1])
    d = np.clip(np.degrees(np.asarray(half_angle, dtype=float)), 0.0, 90.0)
    m, d = np.broadcast_arrays(m, d)
    i = np.clip(np.searchsorted(CONE_TABLE_MACH, m) - 1, 0, CONE_TABLE_MACH.size - 2)
    j = np.clip(np.searchsorted(CONE_TABLE_DEG, d) - 1, 0, CONE_TABLE_DEG.size - 2)
    tm = (m - CONE_TABLE_MACH[i]) / (CONE_TABLE_MACH[i + 1] - CONE_TABLE_MACH[i])
    td = (d - CONE_TABLE_DEG[j]) / (CONE_TABLE_DEG[j + 1] - CONE_TABLE_DEG[j])
    low = table[i, j] * (1.0 - td) + table[i, j + 1] * td
    high = table[i + 1, j] * (1.0 - td) + table[i + 1, j + 1] * td
    return low * (1.0 - tm) + high * tm


def _stations(part: BodyPart) -> tuple[np.ndarray, np.ndarray]:
    """Absolute stations x [m] and weights [m] on ``part``, dense at its small end."""
    u, w = _GL_U, _GL_W
    if part.aft_radius < part.fore_radius:  # dense at the aft (small) end
        xi = part.length * (1.0 - u * u)
    else:
        xi = part.length * u * u
    return part.x_fore + xi, 2.0 * part.length * u * w


def tangent_cone_wave_drag(part: BodyPart, mach, reference_area: float) -> np.ndarray:
    """Supersonic pressure drag of a nose or shoulder by the tangent-cone method.

    Parameters
    ----------
    part : BodyPart
        A :class:`~aerorep.vehicle.geometry.Nose` or a widening
        :class:`~aerorep.vehicle.geometry.Transition`.
    mach : array_like
        Mach number [-], > 1 (1.1 to 6; outside, the table's end values).
    reference_area : float
        S [m^2].

    Returns
    -------
    ndarray
        C_D = (1/S) integral C_p,cone(M, delta(x)) dS/dx dx [-], delta = atan(dr/dx), by
        24-point Gauss-Legendre quadrature in u with x = L u^2 (finite at pointed tips).
    """
    if reference_area <= 0.0:
        raise InputError(f"reference area must be positive, got {reference_area!r}")
    x, w = _stations(part)
    with np.errstate(divide="ignore", invalid="ignore"):
        slope = np.nan_to_num(part.radius_slope(x), nan=0.0, posinf=1e12)
        delta = np.arctan(np.maximum(slope, 0.0))
        weight = part.area_slope(x) * w / reference_area
    m = np.asarray(mach, dtype=float)
    cp = cone_pressure_coefficient_taylor_maccoll(m[..., None], delta)
    return np.sum(cp * weight, axis=-1)


def sonic_pressure_drag_hoerner(part: BodyPart, reference_area: float) -> float:
    """Pressure drag at Mach 1 of a nose or shoulder on S [-], Hoerner's cone in tangent-cone form.

    Parameters
    ----------
    part : BodyPart
        A :class:`~aerorep.vehicle.geometry.Nose` or a widening transition.
    reference_area : float
        S [m^2].

    Returns
    -------
    float
        (1/S) integral sin(delta(x)) dS/dx dx [-], delta = atan(dr/dx) (module notes); for a
        cone of half-angle epsilon, sin(epsilon) on its base area (Hoerner ch. 16).
    """
    if reference_area <= 0.0:
        raise InputError(f"reference area must be positive, got {reference_area!r}")
    if isinstance(part, Nose) and part.shape == "conical":
        eps = math.atan(part.aft_radius / part.length)
        return math.sin(eps) * math.pi * part.aft_radius ** 2 / reference_area
    x, w = _stations(part)
    with np.errstate(divide="ignore", invalid="ignore"):
        slope = np.nan_to_num(part.radius_slope(x), nan=0.0, posinf=1e12)
        delta = np.arctan(np.maximum(slope, 0.0))
        weight = part.area_slope(x) * w / reference_area
    return float(np.sum(np.sin(delta) * weight))


def nose_wave_drag(nose: Nose, mach, reference_area: float) -> np.ndarray:
    """Supersonic nose wave drag [-] on S: (14.2-11) for a cone, tangent-cone otherwise."""
    if nose.shape == "conical":
        theta = math.atan(nose.aft_radius / nose.length)
        return cone_wave_drag_bonney(mach, theta) * math.pi * nose.aft_radius ** 2 / reference_area
    return tangent_cone_wave_drag(nose, mach, reference_area)


def boattail_length_factor(length: float, fore_diameter: float, aft_diameter: float) -> float:
    """phi(gamma) of the boattail method, gamma = length / (d_fore - d_aft) [-] (module notes)."""
    step = fore_diameter - aft_diameter
    if step <= 0.0:
        return 0.0
    gamma = length / step
    return float(np.clip((3.0 - gamma) / 2.0, 0.0, 1.0))


def boattail_pressure_drag_hoerner(base_drag, length: float, fore_radius: float,
                                   aft_radius: float, reference_area: float) -> np.ndarray:
    """Pressure drag of a boattail scaled from the base drag (Hoerner / OpenRocket).

    Parameters
    ----------
    base_drag : array_like
        Base drag coefficient C_D,base(M) on the base's own area [-]
        (:func:`aerorep.aero.drag.base.base_drag_coefficient`).
    length : float
        Boattail length [m].
    fore_radius, aft_radius : float
        Radii at its ends [m], fore > aft.
    reference_area : float
        S [m^2].

    Returns
    -------
    ndarray
        C_D,base (pi (r_f^2 - r_a^2) / S) phi(gamma) [-].
    """
    phi = boattail_length_factor(length, 2.0 * fore_radius, 2.0 * aft_radius)
    ring = math.pi * max(fore_radius ** 2 - aft_radius ** 2, 0.0) / reference_area
    return np.asarray(base_drag, dtype=float) * ring * phi


def merged_transitions(parts) -> list[tuple[str, tuple[int, ...], float, float, float]]:
    """Group the body's transitions into shoulders and boattails (lips merged).

    Returns a list of (kind, part indices, length [m], fore radius [m], aft radius [m]),
    kind ``"shoulder"`` or ``"boattail"``; equal-radius transitions are left out.
    """
    out = []
    i = 0
    while i < len(parts):
        p = parts[i]
        if isinstance(p, Transition) and p.aft_radius < p.fore_radius:
            idx, length, aft = [i], p.length, p.aft_radius
            if i + 1 < len(parts):
                q = parts[i + 1]
                rise = q.aft_radius - q.fore_radius
                if (isinstance(q, Transition) and rise > 0.0 and rise > LIP_SLOPE * q.length
                        and q.aft_radius < p.fore_radius):
                    idx.append(i + 1)
                    length += q.length
                    aft = q.aft_radius
                    i += 1
            out.append(("boattail", tuple(idx), length, p.fore_radius, aft))
        elif isinstance(p, Transition) and p.aft_radius > p.fore_radius:
            out.append(("shoulder", (i,), p.length, p.fore_radius, p.aft_radius))
        i += 1
    return out
