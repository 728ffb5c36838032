"""Drag losses of a rocket in the atmosphere, section 14.4 of the chapter.

Everything here follows Cornelisse, Schöyer & Wakker (1979), ch. 14.4:

* the drag-to-weight ratio (14.4-1) D/(M g0) and its form (14.4-2)
  C_D ½ρV² Λ(t) K with the drag parameter K = S/(M0 g0), quoted in m^2/MN,
  and the initial thrust-to-weight ratio psi0 = F/(M0 g0);
* Table 14.1, the launch vehicles and sounding rockets on a K-psi0 map, with K
  recomputed from each one's diameter and lift-off mass;
* a flight's loss breakdown: ideal delta-v I_sp g0 ln(Λ), gravity loss
  ∫ g sin(gamma) dt, drag loss ∫ D/M dt, and what remains against the burnout
  speed;
* Fig. 14.8: the culmination altitude of a single-stage vertical ascent at
  constant thrust against psi0 for a grid of K, the vacuum (K = 0) and
  impulsive-shot (psi0 -> infinity) limits, and the optimum psi0 for each K.

The vertical ascent is a point mass: dh/dt = V, dV/dt = F/M - D/M - g(h),
dM/dt = -F/(I_sp g0), D = C_D(M∞) ½ρV² S.  Per unit lift-off mass it depends
only on psi0, K, I_sp, Λ = M0/M_bo and the drag law, so one integration serves
every vehicle with the same (psi0, K).  All cases of a grid are integrated at
once with numpy: a fixed-step classical Runge-Kutta (RK4) scheme in burn time
normalised by each case's burn time, then the coast with the speed V as the
independent variable (dh/dV = V / (dV/dt), from V_bo down to 0), which ends
every case exactly at culmination.  The step counts are chosen so the result
agrees with scipy's ``solve_ivp`` (DOP853, rtol 1e-11) to better than 1e-5
relative over the Fig. 14.8 range (tests/unit/test_drag_loss.py).

Atmosphere.  The chapter's reference atmosphere is CIRA 1972 (its ref. [1]);
the memorandum behind Fig. 14.8 (Cornelisse 1973, its ref. [15], in Dutch) is
not at hand and the scan names no other model.  Below 50 km, where all the
drag of these cases acts, CIRA 1972 takes its values from the U.S. Standard
Atmosphere 1962, with which the U.S. Standard Atmosphere 1976 is identical
there; so US 1976 (tabulated once from :func:`aerorep.atmosphere.us1976`) is
used for the chapter case and for user vehicles alike.  An isothermal
exponential atmosphere is available (:func:`exponential_atmosphere_table`) to
show the sensitivity to that choice.

Gravity.  ``"inverse_square"`` (default) g = g0 (R/(R + h))² with the US 1976
Earth radius R = 6356.766 km (US 1976 eq. 17), or ``"flat"`` g = g0.
Altitudes are geometric, above mean sea level inside; culmination altitudes
are returned above the launch site.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np
import pandas as pd

from aerorep.atmosphere import us1976
from aerorep.constants import EARTH_RADIUS, G0, M2_PER_MN
from aerorep.errors import InputError
from aerorep.vehicle.model import DragOverride, Vehicle

DragCallable = Callable[[np.ndarray], np.ndarray]

#: The Fig. 14.8 case: I_sp [s], mass ratio Λ = M0/M_bo [-] and the (14.2-17)
#: drag-law coefficients a, c, a', b' (caption of Fig. 14.8).
CHAPTER_ISP = 220.0
CHAPTER_MASS_RATIO = 3.2
CHAPTER_DRAG_FIT = {"a": 0.4, "c": 0.5, "a_prime": 0.16, "b_prime": 0.74}
#: Gravity models accepted by the ascent functions.
GRAVITY_MODELS = ("inverse_square", "flat")
#: Default RK4 step counts of the burn and of the coast (see the module docstring).
N_BURN = 400
N_COAST = 300
#: psi0 range searched for the optimum constant thrust; an optimum at the upper
#: end means "no interior optimum" (the vacuum case wants an impulsive shot).
OPTIMUM_SEARCH_PSI0 = (1.02, 300.0)


def chapter_drag_law() -> DragCallable:
    """The Fig. 14.8 drag law, (14.2-17a,b) with a = 0.4, c = 0.5, a' = 0.16, b' = 0.74.

    Returns
    -------
    callable
        ``cd(mach) -> ndarray``: C_D = 0.4 + 0.5 M^8 for M < 1 and
        0.16 + 0.74/M for M >= 1 (continuous, 0.9, at M = 1).
    """
    return DragOverride(kind="fit", source="Fig. 14.8", **CHAPTER_DRAG_FIT).cd_at


# ---------------------------------------------------------------------------
# figures of merit: K, psi0, mass ratio, drag-to-weight (14.4-1), (14.4-2)
# ---------------------------------------------------------------------------
def drag_parameter(reference_area: float, liftoff_mass: float) -> float:
    """Drag parameter K = S / (M0 g0), Eq. (14.4-2) [m^2/N].

    Divide by :data:`aerorep.constants.M2_PER_MN` for the chapter's m^2/MN.

    Parameters
    ----------
    reference_area : float
        Reference area S [m^2] (the chapter: the maximum cross-section).
    liftoff_mass : float
        Lift-off mass M0 [kg].
    """
    return reference_area / (liftoff_mass * G0)


def thrust_to_weight(thrust: float, mass: float) -> float:
    """Thrust-to-weight ratio psi = F / (M g0) [-]; psi0 at lift-off (14.4).

    Parameters
    ----------
    thrust : float
        Thrust F [N].
    mass : float
        Mass M [kg] (M0 for psi0).
    """
    return thrust / (mass * G0)


def mass_ratio(liftoff_mass: float, burnout_mass: float) -> float:
    """Mass ratio Λ = M0 / M_bo [-] (the chapter's Λ; Λ(t) = M0/M(t) in (14.4-2))."""
    return liftoff_mass / burnout_mass


@dataclass(frozen=True, slots=True, kw_only=True, eq=False)
class DragToWeight:
    """Drag-to-weight ratio along a flight, Eq. (14.4-1).

    Attributes
    ----------
    time : ndarray
        Time [s].
    ratio : ndarray
        D / (M g0) [-], the deceleration by drag in units of g0.
    max_ratio : float
        Its largest value [-].
    time_of_max : float
        When it occurs [s].
    """

    time: np.ndarray
    ratio: np.ndarray
    max_ratio: float
    time_of_max: float


def drag_to_weight_ratio(time: Sequence[float], drag: Sequence[float],
                         weight: Sequence[float]) -> DragToWeight:
    """Drag-to-weight ratio D/(M g0) along a flight, Eq. (14.4-1).

    Parameters
    ----------
    time : array_like
        Time of each sample [s].
    drag : array_like
        Drag force D [N].
    weight : array_like
        Weight M g0 [N] (the instantaneous mass times g0, as the chapter).

    Returns
    -------
    DragToWeight
    """
    t = np.asarray(time, dtype=float)
    d = np.asarray(drag, dtype=float)
    w = np.asarray(weight, dtype=float)
    if not (t.shape == d.shape == w.shape) or t.ndim != 1 or t.size == 0:
        raise InputError(f"time, drag and weight must be 1-D arrays of one length, got "
                         f"shapes {t.shape}, {d.shape}, {w.shape}")
    if np.any(w <= 0):
        raise InputError("weight must be positive")
    ratio = d / w
    i = int(np.argmax(ratio))
    return DragToWeight(time=t, ratio=ratio, max_ratio=float(ratio[i]), time_of_max=float(t[i]))


@dataclass(frozen=True, slots=True, kw_only=True)
class DragFigures:
    """A vehicle's place on the K-psi0 map (14.4-2).

    Attributes
    ----------
    K_m2_per_MN : float
        Drag parameter S/(M0 g0) [m^2/MN].
    psi0 : float
        Thrust-to-weight of the constant-thrust equivalent motor, average
        thrust (total impulse / burn time) over M0 g0 [-].
    psi0_max : float
        Peak thrust over M0 g0 [-].
    mass_ratio : float
        Λ = M0 / M_bo [-].
    specific_impulse : float
        I_sp = I / (m_p g0) [s].
    reference_area : float
        S [m^2].
    liftoff_mass : float
        M0 [kg].
    total_impulse : float
        I [N s].
    """

    K_m2_per_MN: float
    psi0: float
    psi0_max: float
    mass_ratio: float
    specific_impulse: float
    reference_area: float
    liftoff_mass: float
    total_impulse: float


def vehicle_drag_figures(vehicle: Vehicle) -> DragFigures:
    """K (14.4-2), psi0, mass ratio and I_sp of a vehicle.

    A thrust curve is represented by the constant thrust with the same total
    impulse and burn time (its average thrust); that psi0 places the vehicle
    on the K-psi0 map of Fig. 14.8.
    """
    motor = vehicle.motor
    m0 = vehicle.liftoff_mass
    return DragFigures(
        K_m2_per_MN=drag_parameter(vehicle.reference_area, m0) / M2_PER_MN,
        psi0=thrust_to_weight(motor.average_thrust, m0),
        psi0_max=thrust_to_weight(motor.max_thrust, m0),
        mass_ratio=mass_ratio(m0, vehicle.dry.mass),
        specific_impulse=motor.specific_impulse,
        reference_area=vehicle.reference_area,
        liftoff_mass=m0,
        total_impulse=motor.total_impulse,
    )


# ---------------------------------------------------------------------------
# Table 14.1
# ---------------------------------------------------------------------------
#: Table 14.1 of the chapter as scanned (the scan lost the decimal points:
#: ``scan`` is the raw text, ``K_scan``/``psi0_scan`` our reading of it, NaN
#: where it cannot be read), and, where a source was found, the vehicle's
#: diameter [m], lift-off mass [kg] and lift-off thrust [N] from which K and
#: psi0 are recomputed.  The sources are those of
#: /work/shared/reference/table14_1_crosscheck.csv, whose copy is
#: tests/validation/studies/table14_1/table14_1_crosscheck.csv.
TABLE_14_1: tuple[dict[str, Any], ...] = (
    {"vehicle": "Saturn V", "chapter_name": "Saturn V", "kind": "launch vehicle",
         # "03" reads as 3 or 0.3; the recomputed 2.75 favours 3
         "scan": "03 12", "K_scan": 3.0, "psi0_scan": 1.2, "diameter_m": 10.1, "liftoff_mass_kg": 2_970_000.0,
         "liftoff_thrust_N": 35_100e3,
         "source": "Wikipedia-derived figures (rocket_dictionary.py of Seralyn/rocket_info): "
                "d 10.1 m, 2,970,000 kg, S-IC thrust 35,100 kN"},
    {"vehicle": "Titan IIIE (proxy for IIID)", "chapter_name": "Titan IIID/SLV 5D",
         "kind": "launch vehicle", "scan": "15 2", "K_scan": 1.5, "psi0_scan": 2.0, "diameter_m": 3.05,
         "liftoff_mass_kg": 632_970.0, "liftoff_thrust_N": 10_678e3,
         "source": "Titan IIIE Wikipedia infobox: d 3.05 m core, 632,970 kg, 2 x UA1205 "
                "5,339 kN (core engines not lit at lift-off)"},
    {"vehicle": "Delta", "chapter_name": "Delta", "kind": "launch vehicle", "scan": "4 15",
         "K_scan": 4.0, "psi0_scan": 1.5, "diameter_m": math.nan, "liftoff_mass_kg": math.nan,
         "liftoff_thrust_N": math.nan, "source": "no source found"},
    {"vehicle": "Scout X-1 (proxy for Scout D)", "chapter_name": "Scout D", "kind": "launch vehicle",
         "scan": "5 25", "K_scan": 5.0, "psi0_scan": 2.5, "diameter_m": 1.01, "liftoff_mass_kg": 16_240.0,
         "liftoff_thrust_N": 471e3,
         "source": "Scout X-1 Wikipedia infobox: d 1.01 m, 16,240 kg, Algol 1B 471 kN"},
    {"vehicle": "L III S", "chapter_name": "L III S", "kind": "launch vehicle", "scan": "6 12",
         "K_scan": 6.0, "psi0_scan": 1.2, "diameter_m": math.nan, "liftoff_mass_kg": math.nan,
         "liftoff_thrust_N": math.nan, "source": "no source found"},
    {"vehicle": "Astrobee 10", "chapter_name": "Astrobee 10", "kind": "sounding rocket", "scan": "5",
         "K_scan": math.nan, "psi0_scan": math.nan, "diameter_m": math.nan, "liftoff_mass_kg": math.nan,
         "liftoff_thrust_N": math.nan, "source": "no source found; the scan holds one number"},
    {"vehicle": "Black Brant 5A", "chapter_name": "Black Brant 5A", "kind": "sounding rocket",
         "scan": "13 13", "K_scan": 13.0, "psi0_scan": 13.0, "diameter_m": math.nan,
         "liftoff_mass_kg": math.nan, "liftoff_thrust_N": math.nan, "source": "no source found"},
    {"vehicle": "Agate", "chapter_name": "Agate", "kind": "sounding rocket", "scan": "18 7",
         "K_scan": 18.0, "psi0_scan": 7.0, "diameter_m": math.nan, "liftoff_mass_kg": math.nan,
         "liftoff_thrust_N": math.nan, "source": "no source found"},
    {"vehicle": "Nike-Cajun", "chapter_name": "Nike-Cajun", "kind": "sounding rocket", "scan": "a 33",
         "K_scan": math.nan, "psi0_scan": 33.0, "diameter_m": math.nan, "liftoff_mass_kg": math.nan,
         "liftoff_thrust_N": math.nan, "source": "no source found; K unreadable in the scan"},
    {"vehicle": "Skua 2", "chapter_name": "Skua II", "kind": "sounding rocket", "scan": "23 32",
         "K_scan": 23.0, "psi0_scan": 32.0, "diameter_m": 0.13, "liftoff_mass_kg": 68.0,
         "liftoff_thrust_N": 27e3,
         "source": "Wikipedia 'Skua (rocket)' (cites astronautix): d 0.13 m, 68 kg, 27 kN at "
                "start (4 x Chick boost motors)"},
    {"vehicle": "Skua 2 (d=0.127 m)", "chapter_name": "Skua II", "kind": "sounding rocket",
         "scan": "23 32", "K_scan": 23.0, "psi0_scan": 32.0, "diameter_m": 0.127, "liftoff_mass_kg": 68.0,
         "liftoff_thrust_N": 27e3, "source": "French Wikipedia: d 12.7 cm, 68 kg, 27 kN"},
)


def table14_1_map() -> pd.DataFrame:
    """Table 14.1 vehicles on the K-psi0 map, K recomputed from d and M0 (14.4-2).

    Returns
    -------
    pandas.DataFrame
        One row per vehicle (two for Skua II, whose diameter sources differ):
        ``vehicle``, ``chapter_name``, ``kind`` (launch vehicle or sounding
        rocket), ``scan`` (the chapter's row as scanned), ``K_scan_m2_per_MN``
        and ``psi0_scan`` (our reading, uncertain: the scan lost the decimal
        points), ``diameter_m``, ``liftoff_mass_kg``, ``liftoff_thrust_N``,
        ``reference_area_m2`` (pi d^2/4), ``K_m2_per_MN`` = S/(M0 g0) and
        ``psi0`` = F0/(M0 g0) recomputed (NaN where no source was found), and
        ``source``.
    """
    rows = []
    for r in TABLE_14_1:
        s = math.pi * r["diameter_m"] ** 2 / 4.0
        rows.append({
            "vehicle": r["vehicle"], "chapter_name": r["chapter_name"], "kind": r["kind"],
            "scan": r["scan"], "K_scan_m2_per_MN": r["K_scan"], "psi0_scan": r["psi0_scan"],
            "diameter_m": r["diameter_m"], "liftoff_mass_kg": r["liftoff_mass_kg"],
            "liftoff_thrust_N": r["liftoff_thrust_N"], "reference_area_m2": s,
            "K_m2_per_MN": drag_parameter(s, r["liftoff_mass_kg"]) / M2_PER_MN,
            "psi0": thrust_to_weight(r["liftoff_thrust_N"], r["liftoff_mass_kg"]),
            "source": r["source"],
        })
    return pd.DataFrame(rows)


# ---------------------------------------------------------------------------
# loss breakdown of a flight
# ---------------------------------------------------------------------------
@dataclass(frozen=True, slots=True, kw_only=True)
class LossBreakdown:
    """Velocity budget of a powered flight, ignition to burnout [m/s].

    ``ideal_delta_v - gravity_loss - drag_loss = remainder`` and the remainder
    should equal ``burnout_speed - initial_speed`` up to what the breakdown
    leaves out (thrust off the velocity vector, integration error):
    ``residual = remainder - (burnout_speed - initial_speed)``.
    """

    ideal_delta_v: float
    gravity_loss: float
    drag_loss: float
    remainder: float
    burnout_speed: float
    initial_speed: float
    residual: float
    burn_time: float


def _trapezoid_to(t: np.ndarray, y: np.ndarray, t_end: float) -> float:
    """∫ y dt from t[0] to t_end (trapezoids, y linear inside the last interval)."""
    keep = t < t_end
    tt = np.append(t[keep], t_end)
    yy = np.append(y[keep], np.interp(t_end, t, y))
    from scipy.integrate import trapezoid  # numpy.trapezoid needs numpy >= 2

    return float(trapezoid(yy, tt))


def loss_breakdown(time: Sequence[float], speed: Sequence[float],
                   flight_path_angle: Sequence[float], mass: Sequence[float],
                   drag: Sequence[float], *, specific_impulse: float,
                   burn_time: float | None = None,
                   gravity: float | Sequence[float] = G0) -> LossBreakdown:
    """Ideal delta-v, gravity loss, drag loss and burnout speed of a flight.

    Along the flight path dV/dt = F/M - D/M - g sin(gamma) (thrust along the
    velocity), so V_bo - V_0 = I_sp g0 ln(M0/M_bo) - ∫ g sin(gamma) dt
    - ∫ D/M dt, the integrals over the burn (the chapter's 14.4 and its
    Fig. 14.8 discussion of gravity and drag losses).

    Parameters
    ----------
    time : array_like
        Time from ignition [s], increasing; must reach ``burn_time``.
    speed : array_like
        Speed V [m/s].
    flight_path_angle : array_like
        Flight-path angle gamma above the horizontal [rad] (pi/2 vertical).
    mass : array_like
        Mass M [kg].
    drag : array_like
        Drag force D [N].
    specific_impulse : float
        I_sp [s]; the ideal delta-v is I_sp g0 ln(M(0)/M(t_b)).
    burn_time : float, optional
        End of the burn [s]; default the last time.
    gravity : float or array_like
        Gravitational acceleration along the flight [m/s^2]; default g0.

    Returns
    -------
    LossBreakdown
    """
    t = np.asarray(time, dtype=float)
    v = np.asarray(speed, dtype=float)
    gam = np.asarray(flight_path_angle, dtype=float)
    m = np.asarray(mass, dtype=float)
    d = np.asarray(drag, dtype=float)
    g = np.broadcast_to(np.asarray(gravity, dtype=float), t.shape)
    if not (t.shape == v.shape == gam.shape == m.shape == d.shape) or t.ndim != 1 or t.size < 2:
        raise InputError("time, speed, flight_path_angle, mass and drag must be 1-D arrays "
                         "of one length (at least 2 samples)")
    if np.any(np.diff(t) <= 0):
        raise InputError("time must increase")
    tb = float(t[-1]) if burn_time is None else float(burn_time)
    if not t[0] < tb <= t[-1]:
        raise InputError(f"burn_time {tb} s lies outside the flight's time {t[0]}..{t[-1]} s")
    m_bo = float(np.interp(tb, t, m))
    ideal = specific_impulse * G0 * math.log(m[0] / m_bo)
    gravity_loss = _trapezoid_to(t, g * np.sin(gam), tb)
    drag_loss = _trapezoid_to(t, d / m, tb)
    remainder = ideal - gravity_loss - drag_loss
    v_bo = float(np.interp(tb, t, v))
    return LossBreakdown(ideal_delta_v=ideal, gravity_loss=gravity_loss, drag_loss=drag_loss,
                         remainder=remainder, burnout_speed=v_bo, initial_speed=float(v[0]),
                         residual=remainder - (v_bo - float(v[0])), burn_time=tb)


# ---------------------------------------------------------------------------
# atmosphere and gravity for the ascent kernels
# ---------------------------------------------------------------------------
@dataclass(frozen=True, slots=True, kw_only=True, eq=False)
class AtmosphereTable:
    """Density and speed of sound tabulated against geometric altitude.

    ln(rho) and a are interpolated linearly; above the table rho = 0 (the top,
    1000 km, is far above any drag that matters) and a holds its last value.
    """

    name: str
    altitude: np.ndarray
    log_density: np.ndarray
    speed_of_sound: np.ndarray

    def density_at(self, h: np.ndarray) -> np.ndarray:
        """Density [kg/m^3] at geometric altitude ``h`` [m]."""
        return np.exp(np.interp(h, self.altitude, self.log_density, right=-np.inf))

    def speed_of_sound_at(self, h: np.ndarray) -> np.ndarray:
        """Speed of sound [m/s] at geometric altitude ``h`` [m]."""
        return np.interp(h, self.altitude, self.speed_of_sound)


@lru_cache(maxsize=1)
def us1976_table() -> AtmosphereTable:
    """US Standard Atmosphere 1976 (:func:`aerorep.atmosphere.us1976`), tabulated.

    Every 25 m from -5 km to 120 km, every 1 km to 1000 km; linear ln(rho)
    between the points reproduces us1976 to about 1e-6 relative below 86 km.
    """
    h = np.concatenate([np.arange(-5000.0, 120_000.0, 25.0),
                        np.arange(120_000.0, 1_000_001.0, 1000.0)])
    air = us1976(h)
    return AtmosphereTable(name="US Standard Atmosphere 1976", altitude=h,
                           log_density=np.log(air.density), speed_of_sound=air.speed_of_sound)


def exponential_atmosphere_table(sea_level_density: float = 1.225,
                                 scale_height: float = 7200.0,
                                 speed_of_sound: float = 340.294) -> AtmosphereTable:
    """Isothermal exponential atmosphere rho0 exp(-h/H), constant speed of sound.

    For sensitivity studies only (defaults: US 1976 sea-level rho and a, and a
    7.2 km scale height).
    """
    h = np.array([-5000.0, 1_000_000.0])
    return AtmosphereTable(name=f"exponential, H = {scale_height / 1000:g} km",
                           altitude=h, log_density=math.log(sea_level_density) - h / scale_height,
                           speed_of_sound=np.full(2, speed_of_sound))


def _gravity_function(gravity: str) -> Callable[[np.ndarray], np.ndarray]:
    if gravity == "flat":
        return lambda h: np.full_like(h, G0)
    if gravity == "inverse_square":
        return lambda h: G0 * (EARTH_RADIUS / (EARTH_RADIUS + h)) ** 2
    raise InputError(f"unknown gravity model {gravity!r}", expected=" or ".join(GRAVITY_MODELS))


# ---------------------------------------------------------------------------
# closed forms in vacuum (K = 0)
# ---------------------------------------------------------------------------
def culmination_altitude_vacuum_flat(psi0: np.ndarray | float, *, isp: float,
                                     mass_ratio: float) -> np.ndarray:
    """Culmination altitude in vacuum, flat gravity g0, constant thrust [m].

    Burn: V_bo = c ln Λ - g0 t_b, h_bo = c t_b [1 - ln Λ/(Λ - 1)] - ½ g0 t_b²,
    with c = I_sp g0 and t_b = I_sp (1 - 1/Λ)/psi0; coast: + V_bo²/(2 g0).
    The K = 0 curve of Fig. 14.8 in a flat-Earth model. Valid for psi0 > 1.
    """
    psi = np.asarray(psi0, dtype=float)
    c = isp * G0
    tb = isp * (1.0 - 1.0 / mass_ratio) / psi
    lnl = math.log(mass_ratio)
    v_bo = c * lnl - G0 * tb
    h_bo = c * tb * (1.0 - lnl / (mass_ratio - 1.0)) - 0.5 * G0 * tb**2
    return h_bo + v_bo**2 / (2.0 * G0)


def culmination_altitude_impulsive_vacuum(*, isp: float, mass_ratio: float,
                                          gravity: str = "inverse_square",
                                          site_altitude: float = 0.0) -> float:
    """Culmination altitude of the impulsive shot in vacuum [m above the site].

    All of delta-v = I_sp g0 ln Λ at once: flat gravity dv²/(2 g0); inverse
    square r_c = mu / (mu/r_0 - ½ dv²) with mu = g0 R² (energy conservation).
    """
    dv = isp * G0 * math.log(mass_ratio)
    if gravity == "flat":
        return dv**2 / (2.0 * G0)
    _gravity_function(gravity)
    mu = G0 * EARTH_RADIUS**2
    r0 = EARTH_RADIUS + site_altitude
    denominator = mu / r0 - 0.5 * dv**2
    if denominator <= 0:
        return math.inf
    return mu / denominator - r0


# ---------------------------------------------------------------------------
# the vectorised vertical-ascent kernel
# ---------------------------------------------------------------------------
def _coast_to_culmination(h: np.ndarray, v: np.ndarray, drag_factor: np.ndarray,
                          cd: DragCallable, atm: AtmosphereTable,
                          g: Callable[[np.ndarray], np.ndarray], n: int) -> tuple[np.ndarray, np.ndarray]:
    """RK4 in V from V_bo down to 0: dh/dV = V/a, dt/dV = 1/a, a = -(g + k C_D ½ρV²).

    ``drag_factor`` k = D/(M C_D ½ρV²) = g0 K Λ [m^2/kg].  Returns the
    culmination altitude and the coast time.
    """
    v0 = np.maximum(v, 0.0)
    dv = -v0 / n

    def rhs(hh, vv):
        rho = atm.density_at(hh)
        mach = vv / atm.speed_of_sound_at(hh)
        acc = -(g(hh) + drag_factor * cd(mach) * 0.5 * rho * vv * vv)
        return vv / acc, 1.0 / acc

    hh = np.array(h, dtype=float)
    tt = np.zeros_like(hh)
    for i in range(n):
        vv = v0 + i * dv
        k1h, k1t = rhs(hh, vv)
        k2h, k2t = rhs(hh + 0.5 * dv * k1h, vv + 0.5 * dv)
        k3h, k3t = rhs(hh + 0.5 * dv * k2h, vv + 0.5 * dv)
        k4h, k4t = rhs(hh + dv * k3h, vv + dv)
        hh = hh + dv / 6.0 * (k1h + 2 * k2h + 2 * k3h + k4h)
        tt = tt + dv / 6.0 * (k1t + 2 * k2t + 2 * k3t + k4t)
    return hh, tt


def _burn(psi0: np.ndarray, kk: np.ndarray, isp: float, lam: float, cd: DragCallable,
          atm: AtmosphereTable, g: Callable[[np.ndarray], np.ndarray], h_site: float,
          n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """RK4 over each case's burn (time normalised by t_b); returns h_bo, V_bo, t_b.

    Per unit lift-off mass: F/M = psi0 g0/mu, D/M = g0 K C_D ½ρV|V|/mu with
    mu = M/M0 = 1 - psi0 t/I_sp.  The vehicle waits on the pad while thrust
    is below weight (dV/dt clipped at 0 there).
    """
    tb = isp * (1.0 - 1.0 / lam) / psi0
    dt = tb / n

    def acc(t, hh, vv):
        mu = 1.0 - psi0 * t / isp
        rho = atm.density_at(hh)
        mach = np.abs(vv) / atm.speed_of_sound_at(hh)
        a = (psi0 * G0 - G0 * kk * cd(mach) * 0.5 * rho * vv * np.abs(vv)) / mu - g(hh)
        on_pad = (hh <= h_site) & (vv <= 0.0) & (a < 0.0)
        return np.where(on_pad, 0.0, a)

    h = np.full_like(psi0, h_site)
    v = np.zeros_like(psi0)
    for i in range(n):
        t = i * dt
        a1 = acc(t, h, v)
        h2, v2 = h + 0.5 * dt * v, v + 0.5 * dt * a1
        a2 = acc(t + 0.5 * dt, h2, v2)
        h3, v3 = h + 0.5 * dt * v2, v + 0.5 * dt * a2
        a3 = acc(t + 0.5 * dt, h3, v3)
        h4, v4 = h + dt * v3, v + dt * a3
        a4 = acc(t + dt, h4, v4)
        h = h + dt / 6.0 * (v + 2 * v2 + 2 * v3 + v4)
        v = v + dt / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4)
    return h, v, tb


def _check_model(isp: float, lam: float, gravity: str) -> None:
    if not (isp > 0 and math.isfinite(isp)):
        raise InputError(f"specific impulse must be positive, got {isp} s")
    if not (lam > 1 and math.isfinite(lam)):
        raise InputError(f"mass ratio must exceed 1, got {lam}")
    _gravity_function(gravity)


def culmination_altitude_constant_thrust(
        psi0: np.ndarray | float, K_m2_per_MN: np.ndarray | float, *, isp: float,
        mass_ratio: float, cd: DragCallable, site_altitude: float = 0.0,
        gravity: str = "inverse_square", atmosphere: AtmosphereTable | None = None,
        n_burn: int = N_BURN, n_coast: int = N_COAST) -> np.ndarray:
    """Culmination altitude of a vertical ascent at constant thrust (Fig. 14.8) [m].

    Single stage, thrust psi0 M0 g0 until the propellant M0 (1 - 1/Λ) is
    spent, drag C_D(M) ½ρV² S with the drag parameter K = S/(M0 g0) (14.4-2),
    then the coast to V = 0.  All (psi0, K) pairs are integrated together.

    Parameters
    ----------
    psi0 : float or array_like
        Initial thrust-to-weight ratio F/(M0 g0) [-], > 0 (below 1 the vehicle
        waits on the pad until thrust exceeds weight).
    K_m2_per_MN : float or array_like
        Drag parameter [m^2/MN], >= 0; broadcast against ``psi0``.
    isp : float
        Specific impulse [s].
    mass_ratio : float
        Λ = M0/M_bo [-], > 1.
    cd : callable
        Zero-lift drag coefficient ``cd(mach) -> ndarray`` (vectorised).
    site_altitude : float
        Launch-site altitude above mean sea level [m].
    gravity : {"inverse_square", "flat"}
        Gravity model (module docstring).
    atmosphere : AtmosphereTable, optional
        Default :func:`us1976_table`.
    n_burn, n_coast : int
        RK4 steps of the burn and of the coast.

    Returns
    -------
    ndarray
        Culmination altitude above the launch site [m], the broadcast shape.
    """
    _check_model(isp, mass_ratio, gravity)
    psi, kk = np.broadcast_arrays(np.asarray(psi0, dtype=float),
                                  np.asarray(K_m2_per_MN, dtype=float))
    if np.any(~(psi > 0)) or np.any(~np.isfinite(psi)):
        raise InputError("psi0 must be positive and finite")
    if np.any(~(kk >= 0)) or np.any(~np.isfinite(kk)):
        raise InputError("K must be zero or positive and finite [m^2/MN]")
    atm = us1976_table() if atmosphere is None else atmosphere
    g = _gravity_function(gravity)
    shape = psi.shape
    psi_f, k_f = psi.ravel().copy(), kk.ravel() * M2_PER_MN
    h_bo, v_bo, _ = _burn(psi_f, k_f, isp, mass_ratio, cd, atm, g, site_altitude, n_burn)
    h_c, _ = _coast_to_culmination(h_bo, v_bo, G0 * k_f * mass_ratio, cd, atm, g, n_coast)
    return (h_c - site_altitude).reshape(shape)


def culmination_altitude_impulsive(
        K_m2_per_MN: np.ndarray | float, *, isp: float, mass_ratio: float, cd: DragCallable,
        site_altitude: float = 0.0, gravity: str = "inverse_square",
        atmosphere: AtmosphereTable | None = None, n_coast: int = 2 * N_COAST) -> np.ndarray:
    """Culmination altitude of the impulsive shot, psi0 -> infinity (Fig. 14.8) [m].

    All of delta-v = I_sp g0 ln Λ at t = 0 at the launch site, then the coast
    at the burnout mass (drag deceleration g0 K Λ C_D ½ρV², (14.4-2) with
    Λ(t) = Λ).

    Parameters
    ----------
    K_m2_per_MN : float or array_like
        Drag parameter [m^2/MN], >= 0.
    isp, mass_ratio, cd, site_altitude, gravity, atmosphere
        As :func:`culmination_altitude_constant_thrust`.
    n_coast : int
        RK4 steps of the coast (more than after a burn: the whole delta-v is
        lost at low altitude).

    Returns
    -------
    ndarray
        Culmination altitude above the launch site [m], the shape of K.
    """
    _check_model(isp, mass_ratio, gravity)
    kk = np.asarray(K_m2_per_MN, dtype=float)
    if np.any(~(kk >= 0)) or np.any(~np.isfinite(kk)):
        raise InputError("K must be zero or positive and finite [m^2/MN]")
    atm = us1976_table() if atmosphere is None else atmosphere
    g = _gravity_function(gravity)
    k_f = kk.ravel() * M2_PER_MN
    v0 = np.full_like(k_f, isp * G0 * math.log(mass_ratio))
    h_c, _ = _coast_to_culmination(np.full_like(k_f, site_altitude), v0,
                                   G0 * k_f * mass_ratio, cd, atm, g, n_coast)
    return (h_c - site_altitude).reshape(kk.shape)


@dataclass(frozen=True, slots=True, kw_only=True)
class ConstantThrustOptimum:
    """Best constant thrust for each K.

    Attributes
    ----------
    K_m2_per_MN : ndarray
        The drag parameters [m^2/MN].
    psi0 : ndarray
        Optimum initial thrust-to-weight [-]; NaN where the altitude still rises
        at the top of the searched range (no interior optimum: K = 0 wants an
        impulsive shot).
    altitude : ndarray
        Culmination altitude at that psi0 [m above the site] (at the top of the
        range where there is no interior optimum).
    interior : ndarray of bool
        Whether the optimum lies inside the searched range.
    """

    K_m2_per_MN: np.ndarray
    psi0: np.ndarray
    altitude: np.ndarray
    interior: np.ndarray


def optimum_constant_thrust(K_m2_per_MN: np.ndarray | float, *, isp: float, mass_ratio: float,
                            cd: DragCallable, psi0_range: tuple[float, float] = OPTIMUM_SEARCH_PSI0,
                            n_scan: int = 28, n_refine: int = 12, **ascent: Any) -> ConstantThrustOptimum:
    """Optimum constant thrust-to-weight psi0 for each K (the maxima of Fig. 14.8).

    A log-spaced scan of ``psi0_range`` for all K in one batch, then a second
    batch between the neighbours of each scan's best point, and a parabola
    through the best three points of that; the altitude is evaluated at the
    parabola's vertex (the curve is flat there, so the altitude is accurate to
    the integrator's error even where psi0 is known to ~0.1 %).

    Parameters
    ----------
    K_m2_per_MN : float or array_like
        Drag parameters [m^2/MN].
    isp, mass_ratio, cd
        As :func:`culmination_altitude_constant_thrust`.
    psi0_range : (float, float)
        Searched range of psi0 [-].
    n_scan, n_refine : int
        Points of the scan and of the refinement per K.
    **ascent
        ``site_altitude``, ``gravity``, ``atmosphere``, ``n_burn``, ``n_coast``.
    """
    kk = np.atleast_1d(np.asarray(K_m2_per_MN, dtype=float))
    lo, hi = psi0_range
    scan = np.geomspace(lo, hi, n_scan)
    alt = culmination_altitude_constant_thrust(scan[None, :], kk[:, None], isp=isp,
                                               mass_ratio=mass_ratio, cd=cd, **ascent)
    best = np.argmax(alt, axis=1)
    interior = (best > 0) & (best < n_scan - 1)
    left = scan[np.clip(best - 1, 0, n_scan - 1)]
    right = scan[np.clip(best + 1, 0, n_scan - 1)]
    fine = np.geomspace(left, right, n_refine, axis=1)
    alt_f = culmination_altitude_constant_thrust(fine, kk[:, None], isp=isp,
                                                 mass_ratio=mass_ratio, cd=cd, **ascent)
    j = np.clip(np.argmax(alt_f, axis=1), 1, n_refine - 2)
    rows = np.arange(kk.size)
    x = np.log(np.stack([fine[rows, j - 1], fine[rows, j], fine[rows, j + 1]], axis=1))
    y = np.stack([alt_f[rows, j - 1], alt_f[rows, j], alt_f[rows, j + 1]], axis=1)
    # vertex of the parabola through three points (in ln psi0)
    d1 = (y[:, 1] - y[:, 0]) / (x[:, 1] - x[:, 0])
    d2 = (y[:, 2] - y[:, 1]) / (x[:, 2] - x[:, 1])
    curv = (d2 - d1) / (x[:, 2] - x[:, 0])
    with np.errstate(divide="ignore", invalid="ignore"):
        xv = 0.5 * (x[:, 0] + x[:, 1]) - d1 / (2.0 * curv)
    ok = interior & (curv < 0) & (xv >= x[:, 0]) & (xv <= x[:, 2])
    psi_opt = np.where(ok, np.exp(xv), np.where(interior, fine[rows, j], np.nan))
    at = np.where(np.isnan(psi_opt), hi, psi_opt)
    alt_opt = culmination_altitude_constant_thrust(at, kk, isp=isp, mass_ratio=mass_ratio,
                                                   cd=cd, **ascent)
    return ConstantThrustOptimum(K_m2_per_MN=kk, psi0=psi_opt, altitude=alt_opt,
                                 interior=interior)


# ---------------------------------------------------------------------------
# one ascent with its histories (for loss breakdowns and the report)
# ---------------------------------------------------------------------------
@dataclass(frozen=True, slots=True, kw_only=True, eq=False)
class AscentHistory:
    """Time histories of one vertical ascent, ignition to culmination.

    Attributes
    ----------
    time, altitude, speed, mass, thrust, drag, gravity : ndarray
        [s], [m above MSL], [m/s], [kg], [N], [N], [m/s^2].
    burn_time : float
        [s].
    culmination_altitude : float
        [m above the site].
    culmination_time : float
        [s].
    site_altitude : float
        [m above MSL].
    """

    time: np.ndarray
    altitude: np.ndarray
    speed: np.ndarray
    mass: np.ndarray
    thrust: np.ndarray
    drag: np.ndarray
    gravity: np.ndarray
    burn_time: float
    culmination_altitude: float
    culmination_time: float
    site_altitude: float


def vertical_ascent_history(*, thrust: Callable[[float], float], burn_time: float,
                            liftoff_mass: float, propellant_mass: float, isp: float,
                            reference_area: float, cd: DragCallable, site_altitude: float = 0.0,
                            gravity: str = "inverse_square",
                            atmosphere: AtmosphereTable | None = None,
                            max_step: float | None = None,
                            rtol: float = 1e-10) -> AscentHistory:
    """One vertical ascent with any thrust history, by scipy ``solve_ivp`` (DOP853).

    ``rtol`` is the integrator's relative tolerance (the absolute tolerances scale with it:
    1e4 rtol m, 1e2 rtol m/s, 10 rtol of the mass).

    Mass flow F/(I_sp g0); the vehicle waits on the pad while thrust is below
    weight; the burn ends at ``burn_time`` (the propellant is then spent when
    ∫F dt = I_sp g0 m_p) and the coast ends at V = 0 (an event).

    Parameters
    ----------
    thrust : callable
        Thrust F(t) [N] for 0 <= t <= burn_time.
    burn_time : float
        [s].
    liftoff_mass, propellant_mass : float
        M0 and m_p [kg].
    isp : float
        Specific impulse [s].
    reference_area : float
        S [m^2].
    cd : callable
        ``cd(mach) -> ndarray``.
    site_altitude, gravity, atmosphere
        As :func:`culmination_altitude_constant_thrust`.
    max_step : float, optional
        Largest solver step [s] (default burn_time/50), so a thrust curve's
        corners are followed.
    """
    from scipy.integrate import solve_ivp

    atm = us1976_table() if atmosphere is None else atmosphere
    g = _gravity_function(gravity)
    c = isp * G0
    m_end = liftoff_mass - propellant_mass

    def rhs(t, y, powered):
        h, v, m = y
        f = float(thrust(t)) if powered else 0.0
        h_arr = np.array([h])
        rho = atm.density_at(h_arr)[0]
        mach = abs(v) / atm.speed_of_sound_at(h_arr)[0]
        d = float(cd(np.array([mach]))[0]) * 0.5 * rho * v * abs(v) * reference_area
        a = (f - d) / m - g(h_arr)[0]
        if h <= site_altitude and v <= 0.0 and a < 0.0:
            a = 0.0
        return [v, a, -f / c if powered else 0.0]

    step = burn_time / 50.0 if max_step is None else max_step
    burn = solve_ivp(rhs, (0.0, burn_time), [site_altitude, 0.0, liftoff_mass], args=(True,),
                     method="DOP853", rtol=rtol, atol=[1e4 * rtol, 1e2 * rtol, 10 * rtol],
                     max_step=step,
                     dense_output=False)
    y_bo = burn.y[:, -1].copy()
    y_bo[2] = max(y_bo[2], m_end)

    def apex(t, y, powered):
        return y[1]
    apex.terminal, apex.direction = True, -1
    coast = solve_ivp(rhs, (burn_time, burn_time + 1e5), y_bo, args=(False,), method="DOP853",
                      rtol=rtol, atol=[1e4 * rtol, 1e2 * rtol, 10 * rtol], events=apex)
    t = np.concatenate([burn.t, coast.t[1:]])
    y = np.concatenate([burn.y, coast.y[:, 1:]], axis=1)
    h, v, m = y
    f = np.array([float(thrust(ti)) if ti <= burn_time else 0.0 for ti in burn.t]
                 + [0.0] * (coast.t.size - 1))
    rho = atm.density_at(h)
    drag = cd(np.abs(v) / atm.speed_of_sound_at(h)) * 0.5 * rho * v * np.abs(v) * reference_area
    t_c = float(coast.t_events[0][0]) if coast.t_events[0].size else float(t[-1])
    h_c = float(coast.y_events[0][0][0]) if coast.t_events[0].size else float(h[-1])
    return AscentHistory(time=t, altitude=h, speed=v, mass=m, thrust=f, drag=drag,
                         gravity=g(h), burn_time=burn_time,
                         culmination_altitude=h_c - site_altitude, culmination_time=t_c,
                         site_altitude=site_altitude)


def vehicle_vertical_ascent(vehicle: Vehicle, cd: DragCallable,
                            gravity: str = "inverse_square") -> AscentHistory:
    """The vehicle's own vertical ascent on its thrust curve, US 1976 atmosphere.

    Mass from the motor's impulse-proportional propellant consumption (the
    effective I_sp I/(m_p g0) makes the two agree).
    """
    motor = vehicle.motor
    return vertical_ascent_history(
        thrust=motor.thrust_at, burn_time=motor.burn_time, liftoff_mass=vehicle.liftoff_mass,
        propellant_mass=motor.propellant_mass, isp=motor.specific_impulse,
        reference_area=vehicle.reference_area, cd=cd, site_altitude=vehicle.launch.site_altitude,
        gravity=gravity)


def ascent_loss_breakdown(history: AscentHistory, isp: float) -> LossBreakdown:
    """:func:`loss_breakdown` of a vertical ascent (gamma = pi/2 throughout)."""
    return loss_breakdown(history.time, history.speed, np.full_like(history.time, math.pi / 2),
                          history.mass, history.drag, specific_impulse=isp,
                          burn_time=history.burn_time, gravity=history.gravity)


# ---------------------------------------------------------------------------
# the study (Fig. 14.8 for the chapter case or a user's vehicle)
# ---------------------------------------------------------------------------
@dataclass(frozen=True, slots=True, kw_only=True, eq=False)
class DragLossStudy:
    """Culmination altitude against psi0 and K (Fig. 14.8) for one propulsion case.

    Attributes
    ----------
    name : str
        Which case (the vehicle's name or the chapter's).
    psi0 : ndarray
        Initial thrust-to-weight ratios of the grid [-].
    K_m2_per_MN : ndarray
        Drag parameters of the grid [m^2/MN].
    culmination_altitude : ndarray
        [m above the site], shape (K, psi0).
    impulsive_shot_altitude : ndarray
        psi0 -> infinity, per K [m].
    optimum : ConstantThrustOptimum
        Best constant psi0 per K.
    vacuum_impulsive_altitude : float
        K = 0 and psi0 -> infinity [m] (the chapter's upper bound).
    isp : float
        [s].
    mass_ratio : float
        Λ [-].
    gravity : str
    atmosphere : str
    site_altitude : float
        [m above MSL].
    scaling : str
        How psi0 and K map onto the vehicle (the user's vehicle: thrust scaled
        at fixed total impulse, K through the diameter).
    vehicle_point : DragFigures or None
        The user's vehicle on the map.
    vehicle_altitude : float or None
        Culmination altitude of the constant-thrust equivalent of the vehicle
        at its own (psi0, K) [m].
    """

    name: str
    psi0: np.ndarray
    K_m2_per_MN: np.ndarray
    culmination_altitude: np.ndarray
    impulsive_shot_altitude: np.ndarray
    optimum: ConstantThrustOptimum
    vacuum_impulsive_altitude: float
    isp: float
    mass_ratio: float
    gravity: str
    atmosphere: str
    site_altitude: float
    scaling: str
    vehicle_point: DragFigures | None = None
    vehicle_altitude: float | None = None

    def to_json_dict(self) -> dict[str, Any]:
        """Plain data for ``aerorep study drag-loss --format json``.

        The contract keys ``psi0``, ``K_m2_per_MN``, ``culmination_altitude_m``
        (one list per K), ``optimum_psi0`` (per K; null where there is no
        interior optimum) and ``impulsive_shot_altitude_m`` (per K), and more.
        """
        def fl(x):
            return [None if not math.isfinite(v) else float(v) for v in np.ravel(x)]

        out: dict[str, Any] = {
            "psi0": fl(self.psi0),
            "K_m2_per_MN": fl(self.K_m2_per_MN),
            "culmination_altitude_m": [fl(row) for row in self.culmination_altitude],
            "optimum_psi0": fl(self.optimum.psi0),
            "impulsive_shot_altitude_m": fl(self.impulsive_shot_altitude),
            "optimum_altitude_m": fl(self.optimum.altitude),
            "optimum_is_interior": [bool(b) for b in self.optimum.interior],
            "vacuum_impulsive_altitude_m": float(self.vacuum_impulsive_altitude),
            "name": self.name,
            "specific_impulse_s": float(self.isp),
            "mass_ratio": float(self.mass_ratio),
            "gravity": self.gravity,
            "atmosphere": self.atmosphere,
            "site_altitude_m": float(self.site_altitude),
            "altitude_reference": "above the launch site",
            "scaling": self.scaling,
            "equations": ["(14.4-2)", "(14.2-17)", "Fig. 14.8"],
        }
        if self.vehicle_point is not None:
            p = self.vehicle_point
            out["vehicle"] = {"K_m2_per_MN": p.K_m2_per_MN, "psi0": p.psi0,
                              "psi0_max": p.psi0_max, "mass_ratio": p.mass_ratio,
                              "specific_impulse_s": p.specific_impulse,
                              "culmination_altitude_m": self.vehicle_altitude}
        return out


def drag_loss_study(psi0: Sequence[float], K_m2_per_MN: Sequence[float], *, isp: float,
                    mass_ratio: float, cd: DragCallable, name: str = "",
                    site_altitude: float = 0.0, gravity: str = "inverse_square",
                    atmosphere: AtmosphereTable | None = None,
                    scaling: str = "psi0 and K as given (Fig. 14.8 is per unit lift-off mass)",
                    vehicle_point: DragFigures | None = None) -> DragLossStudy:
    """Fig. 14.8 for any (I_sp, Λ, C_D(M)): the psi0 x K grid, impulsive shot, optima.

    Parameters
    ----------
    psi0 : array_like
        Initial thrust-to-weight ratios [-], > 0.
    K_m2_per_MN : array_like
        Drag parameters [m^2/MN], >= 0.
    isp, mass_ratio, cd, site_altitude, gravity, atmosphere
        As :func:`culmination_altitude_constant_thrust`.
    name, scaling : str
        Labels carried into the result.
    vehicle_point : DragFigures, optional
        A vehicle to place on the map (its constant-thrust equivalent is flown).
    """
    psi = np.atleast_1d(np.asarray(psi0, dtype=float))
    kk = np.atleast_1d(np.asarray(K_m2_per_MN, dtype=float))
    if psi.ndim != 1 or kk.ndim != 1 or psi.size == 0 or kk.size == 0:
        raise InputError("psi0 and K must be non-empty 1-D lists of numbers")
    atm = us1976_table() if atmosphere is None else atmosphere
    ascent = {"site_altitude": site_altitude, "gravity": gravity, "atmosphere": atm}
    grid = culmination_altitude_constant_thrust(psi[None, :], kk[:, None], isp=isp,
                                                mass_ratio=mass_ratio, cd=cd, **ascent)
    imp = culmination_altitude_impulsive(kk, isp=isp, mass_ratio=mass_ratio, cd=cd, **ascent)
    opt = optimum_constant_thrust(kk, isp=isp, mass_ratio=mass_ratio, cd=cd, **ascent)
    vac = culmination_altitude_impulsive_vacuum(isp=isp, mass_ratio=mass_ratio, gravity=gravity,
                                                site_altitude=site_altitude)
    v_alt = None
    if vehicle_point is not None:
        v_alt = float(culmination_altitude_constant_thrust(
            vehicle_point.psi0, vehicle_point.K_m2_per_MN, isp=isp, mass_ratio=mass_ratio,
            cd=cd, **ascent))
    return DragLossStudy(name=name, psi0=psi, K_m2_per_MN=kk, culmination_altitude=grid,
                         impulsive_shot_altitude=imp, optimum=opt, vacuum_impulsive_altitude=vac,
                         isp=isp, mass_ratio=mass_ratio, gravity=gravity, atmosphere=atm.name,
                         site_altitude=site_altitude, scaling=scaling,
                         vehicle_point=vehicle_point, vehicle_altitude=v_alt)


def chapter_fig14_8_study(psi0: Sequence[float] | None = None,
                          K_m2_per_MN: Sequence[float] | None = None,
                          **kwargs: Any) -> DragLossStudy:
    """Fig. 14.8 for the chapter's case: I_sp 220 s, Λ 3.2, (14.2-17) a 0.4, c 0.5, a' 0.16, b' 0.74.

    Defaults: psi0 1.5..10 (40 points), K 0..30 m^2/MN (8 points), the CLI's
    defaults; US 1976 atmosphere, inverse-square gravity, sea-level launch.
    """
    psi = np.linspace(1.5, 10.0, 40) if psi0 is None else psi0
    kk = np.linspace(0.0, 30.0, 8) if K_m2_per_MN is None else K_m2_per_MN
    return drag_loss_study(psi, kk, isp=CHAPTER_ISP, mass_ratio=CHAPTER_MASS_RATIO,
                           cd=chapter_drag_law(), name="Cornelisse et al. (1979) Fig. 14.8",
                           **kwargs)


def vehicle_drag_loss_study(vehicle: Vehicle, cd: DragCallable,
                            psi0: Sequence[float] | None = None,
                            K_m2_per_MN: Sequence[float] | None = None,
                            gravity: str = "inverse_square") -> DragLossStudy:
    """Fig. 14.8 for a user's vehicle with its own C_D(M).

    The vehicle keeps its lift-off mass, mass ratio and total impulse (so its
    I_sp = I/(m_p g0)); psi0 scales a constant thrust at that fixed total
    impulse (burn time I/(psi0 M0 g0)); K varies through the reference
    diameter at fixed mass, with C_D(M) unchanged (a geometrically scaled
    shape).  Because the ascent depends only on (psi0, K, I_sp, Λ, C_D), the
    same curves hold for K varied through the whole mass at fixed Λ.  US 1976
    atmosphere from the launch-site altitude.

    Parameters
    ----------
    vehicle : Vehicle
    cd : callable
        The vehicle's zero-lift ``cd(mach) -> ndarray``.
    psi0, K_m2_per_MN : array_like, optional
        Grids; default psi0 1.5..10 (40) and K 0..30 m^2/MN (8).
    gravity : {"inverse_square", "flat"}
    """
    figures = vehicle_drag_figures(vehicle)
    psi = np.linspace(1.5, 10.0, 40) if psi0 is None else psi0
    kk = np.linspace(0.0, 30.0, 8) if K_m2_per_MN is None else K_m2_per_MN
    return drag_loss_study(
        psi, kk, isp=figures.specific_impulse, mass_ratio=figures.mass_ratio, cd=cd,
        name=vehicle.name, site_altitude=vehicle.launch.site_altitude, gravity=gravity,
        scaling="thrust scaled at fixed total impulse; K through the reference diameter "
                "at fixed mass (C_D(M) unchanged)",
        vehicle_point=figures)


# ---------------------------------------------------------------------------
# command-line helpers and summary.json
# ---------------------------------------------------------------------------
_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


#: Most values of a ``start:stop:count`` range (each K or psi0 value is a flown ascent).
MAX_RANGE_COUNT = 2000


def parse_range(text: str, *, option: str = "range") -> np.ndarray:
    """``"start:stop:count"`` -> ``numpy.linspace(start, stop, count)``.

    A single number gives a one-element array. ``count`` is a whole number
    >= 1 (1 only when start equals stop) and stop >= start.

    Raises
    ------
    InputError
        For anything else, naming ``option`` (e.g. ``--psi0``).
    """
    expected = "start:stop:count, e.g. 1.5:10:40, or one number"
    s = str(text).strip()
    if re.fullmatch(_NUMBER, s):
        value = float(s)
        if not math.isfinite(value):
            raise InputError(f"must be a finite number, got {text!r}", key=option, expected=expected)
        return np.array([value])
    parts = s.split(":")
    if len(parts) != 3 or not all(re.fullmatch(_NUMBER, p.strip()) for p in parts[:2]):
        raise InputError(f"cannot read {text!r} as a range", key=option, expected=expected)
    if not re.fullmatch(r"\+?\d+", parts[2].strip()):
        raise InputError(f"count must be a whole number, got {parts[2]!r} in {text!r}",
                         key=option, expected=expected)
    start, stop, count = float(parts[0]), float(parts[1]), int(parts[2])
    if not (math.isfinite(start) and math.isfinite(stop)):
        raise InputError(f"start and stop must be finite, got {text!r}", key=option,
                         expected=expected)
    if not 1 <= count <= MAX_RANGE_COUNT:
        raise InputError(f"count must be from 1 to {MAX_RANGE_COUNT}, got {count}", key=option,
                         expected=expected)
    if stop < start:
        raise InputError(f"stop {stop:g} is below start {start:g}", key=option, expected=expected)
    if count == 1 and stop != start:
        raise InputError(f"count 1 needs start == stop, got {text!r}", key=option,
                         expected=expected)
    return np.linspace(start, stop, count)


def drag_loss_summary(vehicle: Vehicle, cd: DragCallable,
                      losses: LossBreakdown | None = None) -> dict[str, Any]:
    """The drag-loss keys of ``summary.json`` (flat, unit in the name).

    ``drag_parameter_m2_per_MN`` K (14.4-2); ``thrust_to_weight`` psi0 of the
    constant-thrust equivalent (average thrust over M0 g0);
    ``drag_loss_m_s``, ``gravity_loss_m_s``, ``ideal_delta_v_m_s``,
    ``burnout_speed_m_s`` from ``losses`` (a flight's breakdown) or, when it
    is not given, from the vehicle's vertical point-mass ascent on its own
    thrust curve (:func:`vehicle_vertical_ascent`); ``loss_basis`` says which;
    ``max_drag_to_weight`` (14.4-1) and ``vertical_culmination_altitude_m``
    when the vertical ascent was flown.
    """
    fig = vehicle_drag_figures(vehicle)
    out: dict[str, Any] = {
        "drag_parameter_m2_per_MN": fig.K_m2_per_MN,
        "thrust_to_weight": fig.psi0,
    }
    history = None
    if losses is None:
        history = vehicle_vertical_ascent(vehicle, cd)
        if not float(np.max(history.speed)) > 0.0:  # the thrust never lifts the weight
            out.update({"ideal_delta_v_m_s": None, "drag_loss_m_s": None,
                        "gravity_loss_m_s": None, "burnout_speed_m_s": 0.0,
                        "loss_basis": "vertical point-mass ascent: the thrust never exceeds "
                                      "the weight, no lift-off",
                        "max_drag_to_weight": 0.0, "vertical_culmination_altitude_m": 0.0})
            return out
        losses = ascent_loss_breakdown(history, fig.specific_impulse)
        basis = "vertical point-mass ascent, US 1976, inverse-square gravity"
    else:
        basis = "flight"
    out.update({
        "ideal_delta_v_m_s": losses.ideal_delta_v,
        "drag_loss_m_s": losses.drag_loss,
        "gravity_loss_m_s": losses.gravity_loss,
        "burnout_speed_m_s": losses.burnout_speed,
        "loss_basis": basis,
    })
    if history is not None:
        dw = drag_to_weight_ratio(history.time, history.drag, history.mass * G0)
        out["max_drag_to_weight"] = dw.max_ratio
        out["vertical_culmination_altitude_m"] = history.culmination_altitude
    return out
