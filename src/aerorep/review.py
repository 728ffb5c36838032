"""Design-review checks: the vehicle file's ``requirements`` judged against the results.

Each requirement gets a status:

* ``pass``: met with room to spare;
* ``warn``: met, but within :data:`WARN_FRACTION` of the limit (a small change of
  the design or of a dispersed input could break it);
* ``fail``: not met;
* ``not evaluated``: the quantity could not be computed (e.g. no flight).

The figure judged for each key, and over which part of the flight, is stated in
:data:`CHECKS`; the report prints it beside the status.

The stability limits (static margin minimum and maximum, damping ratio minimum) are
judged from rail exit to the end of the dense-air flight, the last moment the dynamic
pressure is at least ``requirements.stability_q_fraction`` of its maximum
(:func:`stability_window_end`, default 5 %): higher up the aerodynamic moments vanish, the
damping ratio of (14.3-8) falls like the square root of the density whatever the design,
and neither weathercocking nor gust response is left to judge.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: A met requirement within this fraction of its limit is a warning [-].
WARN_FRACTION = 0.10


@dataclass(frozen=True, slots=True)
class Check:
    """How one requirement key is judged: the figure, its sense and the words for it."""

    key: str
    label: str
    unit: str
    figure: str
    sense: str  # "min": value >= limit, "max": value <= limit
    what: str


CHECKS = {
    "static_margin_min": Check(
        "static_margin_min", "Static margin, minimum", "calibres", "static_margin_min", "min",
        "lowest (x_np - x_cg)/d in the dense-air flight, (14.3-3)"),
    "static_margin_max": Check(
        "static_margin_max", "Static margin, maximum", "calibres", "static_margin_max", "max",
        "highest (x_np - x_cg)/d in the dense-air flight (over-stable: weathercocks)"),
    "rail_exit_speed_min": Check(
        "rail_exit_speed_min", "Rail-exit speed, minimum", "m/s", "rail_exit_speed", "min",
        "speed after travelling the rail length, when the last rail contact leaves it"),
    "damping_ratio_min": Check(
        "damping_ratio_min", "Short-period damping ratio, minimum", "", "damping_ratio_min",
        "min", "lowest damping ratio of (14.3-8) in the dense-air flight: the chapter's "
        "fixed flight path, without the normal force's flight-path term that the "
        "short-period tables' column 'ζ with Z_α' adds"),
    "max_dynamic_pressure": Check(
        "max_dynamic_pressure", "Dynamic pressure, maximum", "Pa", "max_dynamic_pressure",
        "max", "highest q = rho V^2 / 2 of the flight with wind"),
    "max_q_alpha": Check(
        "max_q_alpha", "q·α, maximum", "Pa rad", "max_q_alpha", "max",
        "highest q |alpha| of the flight with wind (the structural load index)"),
}


def stability_window_end(time, dynamic_pressure, fraction: float) -> float:
    """End [s] of the flight over which the stability limits are judged.

    The last time the dynamic pressure is at least ``fraction`` of its maximum over the
    samples given (``time`` [s] and ``dynamic_pressure`` [Pa] along the free flight):
    the window runs from rail exit to there, so it holds rail exit, however slow, and
    the whole powered ascent. ``fraction`` 0 gives the last sample (apogee); NaN if no
    sample is finite.
    """
    t = np.asarray(time, dtype=float)
    q = np.asarray(dynamic_pressure, dtype=float)
    ok = np.isfinite(t) & np.isfinite(q)
    if not ok.any():
        return math.nan
    t, q = t[ok], q[ok]
    return float(t[q >= float(fraction) * q.max()].max())


def judge(limit: float, value: float | None, sense: str) -> str:
    """``pass``, ``warn``, ``fail`` or ``not evaluated`` for one value against its limit."""
    if value is None or not math.isfinite(value):
        return "not evaluated"
    if sense == "min":
        if value < limit:
            return "fail"
        return "warn" if value < limit + WARN_FRACTION * abs(limit) else "pass"
    if value > limit:
        return "fail"
    return "warn" if value > limit - WARN_FRACTION * abs(limit) else "pass"


def evaluate_requirements(requirements, figures: dict, where: dict | None = None) -> dict:
    """Judge every requirement the vehicle file sets.

    Parameters
    ----------
    requirements : aerorep.vehicle.model.Requirements
    figures : dict
        The computed figures named in :data:`CHECKS` (``static_margin_min``,
        ``rail_exit_speed`` ...), SI units; missing ones are ``not evaluated``.
    where : dict, optional
        Words appended to a check's ``what`` per figure name (the window judged and
        where the value was found).

    Returns
    -------
    dict
        key -> {"limit", "value", "status", "what"} in SI units, in the order of
        :data:`CHECKS`.
    """
    out = {}
    for key, check in CHECKS.items():
        limit = getattr(requirements, key)
        if limit is None:
            continue
        value = figures.get(check.figure)
        value = None if value is None else float(value)
        extra = (where or {}).get(check.figure)
        out[key] = {"limit": float(limit), "value": value,
                    "status": judge(float(limit), value, check.sense),
                    "what": check.what + (f"; {extra}" if extra else "")}
    return out
