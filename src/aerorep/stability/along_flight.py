"""Static and dynamic stability along a flown trajectory (14.3), and the roll check (14.3.3).

Takes a :class:`aerorep.flight.FlightResult` and the coefficient table it was flown
with, and evaluates at every free-flight sample (rail exit to apogee):

* the static margin (x_np(M) - x_cg(t))/d, (14.3-3) with the positive-stable sign
  (the flight frame's ``static_margin``);
* c1, c2 of (14.3-9), the poles (14.3-8), natural frequency, damping ratio, time to
  half amplitude and period (14.3-10), and the trim angle from thrust misalignment
  (14.3-7), by :func:`aerorep.stability.short_period.short_period_history`;
* the roll rate of fin cant, linear rolling with the roll inertia from p = 0 at rail
  exit (relaxing toward the steady p = -C_l_delta delta 2V/(C_l_p d), kept where the air
  is too thin to change it), against the pitch natural frequency: every crossing is a
  roll-resonance point (Fig. 14.7).

:func:`nonlinear_check` flies the vehicle again with a pitch-rate kick at max q
and fits frequency and damping to the difference of the two angle-of-attack
histories, to check the linear model against the non-linear flight.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from aerorep.stability.roll_resonance import (
    roll_rate_history_linear_rolling,
    roll_resonance_crossings,
    steady_roll_rate_history,
)
from aerorep.stability.short_period import ShortPeriodHistory, short_period_history

#: Length of the window the non-linear response is fitted over [periods]; the linear model
#: is taken at the window's middle (the flight point drifts over it: speed, mass, Mach).
FIT_PERIODS = 2.0

#: Flight points quoted in summary.json's ``short_period``.
POINTS = ("rail_exit", "burnout", "max_q")


@dataclass(frozen=True, slots=True, eq=False)
class FlightStability:
    """Stability along one flight.

    Attributes
    ----------
    history : ShortPeriodHistory
        Over the free-flight samples (rail exit to apogee).
    samples : pandas.DataFrame
        The flight samples it was computed from (SI, names of
        :data:`aerorep.stability.short_period.REQUIRED_COLUMNS`), plus ``mach``,
        ``altitude_m``, ``static_margin_cal``, ``roll_rate_rad_s`` (with the roll inertia,
        :func:`~aerorep.stability.roll_resonance.roll_rate_history_linear_rolling`) and
        ``steady_roll_rate_rad_s``.
    points : dict
        ``rail_exit``, ``burnout``, ``max_q`` -> ``natural_frequency_rad_s``,
        ``damping_ratio``, ``time_to_half_s``, ``period_s``, ``time_s`` (those reached),
        by the chapter's model (14.3-8), and ``damping_ratio_with_normal_force``, the
        same with the normal force's flight-path term.
    roll_resonance : list of dict
        Crossings of |p| and the pitch natural frequency (empty if none).
    """

    history: ShortPeriodHistory
    samples: pd.DataFrame
    points: dict
    roll_resonance: list

    def minimum_damping_ratio(self) -> float:
        """The lowest damping ratio of (14.3-8) from rail exit to apogee [-]."""
        z = np.asarray(self.history.damping_ratio, dtype=float)
        return float(np.nanmin(z)) if np.any(np.isfinite(z)) else float("nan")


def flight_samples(flight, table) -> pd.DataFrame:
    """The free-flight samples of ``flight`` as :func:`short_period_history` wants them."""
    f = flight.frame
    free = f[(f["phase"] != "rail") & (f["airspeed"] > 1.0)].drop_duplicates("time")
    slopes = table.slopes()
    mach = free["mach"].to_numpy()
    cna = np.interp(mach, slopes["mach"].to_numpy(), slopes["CN_alpha"].to_numpy())
    return pd.DataFrame({
        "time_s": free["time"].to_numpy(),
        "speed_m_s": free["airspeed"].to_numpy(),
        "density_kg_m3": free["density"].to_numpy(),
        "pitch_inertia_kg_m2": free["pitch_inertia"].to_numpy(),
        "roll_inertia_kg_m2": free["roll_inertia"].to_numpy(),
        "pitch_inertia_rate_kg_m2_s": free["pitch_inertia_rate"].to_numpy(),
        "mass_flow_kg_s": np.maximum(free["mass_flow"].to_numpy(), 0.0),
        "x_cg_m": free["cg"].to_numpy(),
        "Cm_damping": free["cm_damping"].to_numpy(),
        "CN_alpha": cna,
        "x_np_m": free["x_np"].to_numpy(),
        "thrust_n": free["thrust"].to_numpy(),
        "mass_kg": free["mass"].to_numpy(),
        "mach": mach,
        "altitude_m": free["altitude"].to_numpy(),
        "static_margin_cal": free["static_margin"].to_numpy(),
    })


def stability_along_flight(vehicle, flight, table, *,
                           initial_roll_rate_rad_s: float = 0.0,
                           extra_points: dict | None = None) -> FlightStability:
    """Short-period modes and roll resonance over the flight (see the module notes).

    ``initial_roll_rate_rad_s``: the roll rate at the first free-flight sample (0 off the
    rail; a stage's upper configuration takes over the stack's spin at separation).
    ``extra_points``: more named points {name: time [s]} for ``points``, after those of
    :data:`POINTS` (a stage's separation and ignition)."""
    samples = flight_samples(flight, table)
    history = short_period_history(
        samples, reference_area_m2=vehicle.reference_area,
        reference_length_m=vehicle.reference_diameter,
        x_exit_m=vehicle.propulsion.nozzle_exit,
        thrust_misalignment_rad=vehicle.propulsion.thrust_misalignment)
    slopes = table.slopes()
    roll_rate = np.zeros(len(samples))
    steady = np.zeros(len(samples))
    qbar = 0.5 * samples["density_kg_m3"].to_numpy() * samples["speed_m_s"].to_numpy() ** 2
    canted = bool(vehicle.fins) and any(f.cant != 0.0 for f in vehicle.fins)
    if len(samples) and (canted or initial_roll_rate_rad_s != 0.0):
        # the forcing of every set at its own cant, summed (Cl_cant), as per radian of a
        # unit "cant"; a configuration without fins has no damping and keeps its spin
        mach = samples["mach"].to_numpy()
        c_l_p = np.interp(mach, slopes["mach"], slopes["Cl_p"])
        c_l_cant = np.interp(mach, slopes["mach"], slopes["Cl_cant"])
        speed = samples["speed_m_s"].to_numpy()
        damped = c_l_p < 0.0
        if np.any(damped):
            steady[damped] = steady_roll_rate_history(
                c_l_delta=c_l_cant[damped], cant_rad=1.0, c_l_p=c_l_p[damped],
                speed_m_s=speed[damped], reference_length_m=vehicle.reference_diameter)
        roll_rate = roll_rate_history_linear_rolling(
            time_s=samples["time_s"].to_numpy(), c_l_delta=c_l_cant, cant_rad=1.0,
            c_l_p=c_l_p, speed_m_s=speed,
            dynamic_pressure_pa=qbar,
            roll_inertia_kg_m2=samples["roll_inertia_kg_m2"].to_numpy(),
            reference_area_m2=vehicle.reference_area,
            reference_length_m=vehicle.reference_diameter,
            initial_rate_rad_s=initial_roll_rate_rad_s)
    samples["roll_rate_rad_s"] = roll_rate
    samples["steady_roll_rate_rad_s"] = steady
    wn = np.asarray(history.natural_frequency_rad_s, dtype=float)
    crossings = []
    if np.any(roll_rate != 0.0):
        crossings = roll_resonance_crossings(samples["time_s"].to_numpy(),
                                             samples["altitude_m"].to_numpy(), roll_rate, wn)
        # the dynamic pressure of each crossing: the higher, the larger the pitch loads
        for c in crossings:
            c["dynamic_pressure_pa"] = float(np.interp(c["time_s"], samples["time_s"], qbar))
    points = {}
    times = {name: float(flight.events[name]["time_s"]) for name in POINTS
             if name in flight.events}
    times.update({name: float(t) for name, t in (extra_points or {}).items()})
    if not len(history.time_s):
        times = {}
    for name, t in times.items():
        t = min(max(t, float(history.time_s[0])), float(history.time_s[-1]))
        modes = history.at(t)
        full = _modes_with_normal_force(history, t)
        points[name] = {
            "time_s": t,
            "natural_frequency_rad_s": _f(modes.natural_frequency_rad_s),
            "damping_ratio": _f(modes.damping_ratio),
            "time_to_half_s": _f(modes.time_to_half_s),
            "period_s": _f(modes.period_s),
            "damping_ratio_with_normal_force": full[1],
            "natural_frequency_with_normal_force_rad_s": full[0],
        }
    return FlightStability(history=history, samples=samples, points=points,
                           roll_resonance=crossings)


def _f(x) -> float:
    value = float(np.asarray(x).ravel()[0])
    return value


def _modes_with_normal_force(history: ShortPeriodHistory, t: float) -> tuple[float, float]:
    """(natural frequency, damping ratio) of the (alpha, q) model with the Z_alpha term."""
    import control

    try:
        system = history.system_at(t, flight_path_term=True)
    except Exception:  # noqa: BLE001 - a missing mass column: report not computed
        return float("nan"), float("nan")
    wn, zeta, _poles = control.damp(system, doprint=False)
    if len(wn) == 0:
        return float("nan"), float("nan")
    k = int(np.argmin(zeta))
    return float(wn[k]), float(zeta[k])


@dataclass(frozen=True, slots=True)
class NonlinearCheck:
    """Frequency and damping fitted to the non-linear flight's response to a pitch kick.

    Attributes: time_s of the kick, kick_rad_s, fitted natural_frequency_rad_s and
    damping_ratio, and the linear model's with_normal_force / chapter values at
    linear_time_s, the middle of the fit window (the fit averages over the window).
    """

    time_s: float
    kick_rad_s: float
    natural_frequency_rad_s: float
    damping_ratio: float
    linear_natural_frequency_rad_s: float
    linear_damping_ratio: float
    chapter_natural_frequency_rad_s: float
    chapter_damping_ratio: float
    linear_time_s: float = math.nan


def nonlinear_check(prepared, flight, stability: FlightStability, *,
                    kick_rad_s: float | None = None, wind: bool = False) -> NonlinearCheck | None:
    """Fly again with a pitch-rate kick at max q and fit the short-period mode.

    The angle-of-attack difference between the kicked and the unkicked flight over
    :data:`FIT_PERIODS` periods, times sqrt(wn(t) / wn(t0)) of the linear model (the WKB
    amplitude change of an oscillator whose stiffness changes slowly, which is not damping),
    is fitted with A exp(-zeta wn t) sin(wd t + phi) (least squares, scipy); returns None
    when the linear model has no oscillatory mode at max q or anywhere in the window.
    """
    from scipy.optimize import curve_fit

    from aerorep.flight import fly_prepared

    point = stability.points.get("max_q")
    if point is None or not math.isfinite(point.get("period_s", float("nan"))):
        return None
    t0 = point["time_s"]
    wn_lin = point["natural_frequency_with_normal_force_rad_s"]
    if not math.isfinite(wn_lin) or wn_lin <= 0:
        return None
    if kick_rad_s is None:
        kick_rad_s = 0.002 * wn_lin  # an angle-of-attack amplitude of about 0.1 deg
    step = min(0.01, 2.0 * math.pi / wn_lin / 60.0)
    duration = FIT_PERIODS * 2.0 * math.pi / wn_lin
    burnout = flight.events.get("burnout", {}).get("time_s")
    if burnout is not None and t0 - step < burnout < t0 + duration:
        # the motor stops inside the fit window (max q is often at burnout): the linear
        # model holds one state, so kick just after burnout, in the coast
        t0 = float(burnout) + 2.0 * step
        if t0 > float(stability.history.time_s[-1]):
            return None
        modes = stability.history.at(t0)
        wn_lin, zeta_lin = _modes_with_normal_force(stability.history, t0)
        point = dict(point, time_s=t0, damping_ratio_with_normal_force=zeta_lin,
                     natural_frequency_with_normal_force_rad_s=wn_lin,
                     natural_frequency_rad_s=_f(modes.natural_frequency_rad_s),
                     damping_ratio=_f(modes.damping_ratio))
    # the unkicked flight is flown with a zero kick at the same time, so that both integrate
    # the same phases and their difference is the kick's alone: a phase restarts with a
    # small step, and an unsplit coast's q differs by up to 4e-4 rad/s on the Mach 4 example
    # (the fit here moves by under 0.01 %, but nothing depends on that)
    base = fly_prepared(prepared, wind=wind, pitch_kick=(t0, 0.0), max_time=t0 + duration,
                        output_step=step)
    kicked = fly_prepared(prepared, wind=wind, pitch_kick=(t0, kick_rad_s),
                          max_time=t0 + duration, output_step=step)
    mid = min(t0 + 0.5 * duration, float(stability.history.time_s[-1]))
    modes = stability.history.at(mid)
    wn_mid, zeta_mid = _modes_with_normal_force(stability.history, mid)
    point = dict(point, damping_ratio_with_normal_force=zeta_mid,
                 natural_frequency_with_normal_force_rad_s=wn_mid,
                 natural_frequency_rad_s=_f(modes.natural_frequency_rad_s),
                 damping_ratio=_f(modes.damping_ratio))
    tb = base.frame.drop_duplicates("time")
    tk = kicked.frame.drop_duplicates("time")
    t = np.arange(t0 + step, t0 + duration, step)
    if t.size < 20:
        return None
    da = (np.interp(t, tk["time"], tk["alpha"]) - np.interp(t, tb["time"], tb["alpha"]))
    tau = t - t0
    # the stiffness changes over the window (speed, density): the amplitude of a slowly
    # varying oscillator goes as wn(t)^(-1/2) (WKB, the adiabatic invariant), which is not
    # damping; taken out before the fit, so the fitted decay is the damping alone
    samples = np.linspace(t0, t0 + duration, 5)
    wn_t = np.array([_modes_with_normal_force(stability.history,
                                              min(float(x), float(stability.history.time_s[-1])))[0]
                     for x in samples])
    if not (np.all(np.isfinite(wn_t)) and np.all(wn_t > 0)):
        return None  # no oscillatory mode somewhere in the window: nothing to compare
    da = da * np.sqrt(np.interp(t, samples, wn_t) / wn_t[0])

    def model(x, amp, sigma, wd, phi):
        return amp * np.exp(-sigma * x) * np.sin(wd * x + phi)

    wd0 = wn_lin * math.sqrt(max(1.0 - point["damping_ratio_with_normal_force"] ** 2, 0.05))
    guess = (float(np.max(np.abs(da))), point["damping_ratio_with_normal_force"] * wn_lin, wd0,
             0.0)
    try:
        (_amp, sigma, wd, _phi), _ = curve_fit(model, tau, da, p0=guess, maxfev=20000)
    except RuntimeError:
        return None
    wn = math.hypot(sigma, wd)
    return NonlinearCheck(time_s=t0, kick_rad_s=kick_rad_s, natural_frequency_rad_s=wn,
                          damping_ratio=sigma / wn,
                          linear_natural_frequency_rad_s=point[
                              "natural_frequency_with_normal_force_rad_s"],
                          linear_damping_ratio=point["damping_ratio_with_normal_force"],
                          chapter_natural_frequency_rad_s=point["natural_frequency_rad_s"],
                          chapter_damping_ratio=point["damping_ratio"], linear_time_s=mid)
