"""Quick performance estimates that need no trajectory.

The flight simulation (a later part of aerorep) replaces these where it runs;
they remain useful to choose ranges and to check its results.
"""

from __future__ import annotations

import math

from aerorep.atmosphere import us1976
from aerorep.constants import G0
from aerorep.vehicle.model import Vehicle


def ideal_burnout_speed_vertical(vehicle: Vehicle) -> float:
    """Burnout speed of a vertical ascent without drag [m/s].

    Tsiolkovsky's ideal delta-v, I_sp g0 ln(M0/M_bo), less the gravity loss
    g0 t_b of a vertical burn (the chapter's 14.4 with K = 0). Never negative.
    An upper bound on the real burnout speed: drag is left out.
    """
    motor = vehicle.motor
    m0 = vehicle.liftoff_mass
    m_bo = vehicle.dry.mass
    dv = motor.effective_exhaust_velocity * math.log(m0 / m_bo)
    return max(0.0, dv - G0 * motor.burn_time)


def estimated_design_mach(vehicle: Vehicle) -> float:
    """Mach number at which to quote the coefficients when the vehicle file names none.

    :func:`ideal_burnout_speed_vertical` over the speed of sound at the launch
    site, clipped to 0.1 to 6 and rounded to two decimals. It ignores drag, so
    it overestimates: it sets the coefficient table's range before the flight, whose
    highest Mach number then becomes the design Mach
    (:func:`aerorep.results.flown_design_mach`); it stays the design Mach only when
    nothing flies.
    """
    if vehicle.aerodynamics.design_mach is not None:
        return vehicle.aerodynamics.design_mach
    a = float(us1976(vehicle.launch.site_altitude).speed_of_sound)
    mach = ideal_burnout_speed_vertical(vehicle) / a
    return round(min(6.0, max(0.1, mach)), 2)
