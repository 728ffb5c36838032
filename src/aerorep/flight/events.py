"""Event functions of the flight phases, for :func:`scipy.integrate.solve_ivp`.

State vector of every phase: y = (x, z, u, w, theta, q), see
:mod:`aerorep.flight.trajectory`. Each factory returns a function
``event(t, y) -> float`` whose zero is the event, with the scipy attributes
``terminal`` and ``direction`` set.
"""

from __future__ import annotations

import math

#: Speed along the rail below which a vehicle whose motor has burnt out is taken to
#: have stopped on the rail [m/s] (far below any flying rail-exit speed).
RAIL_STOP_SPEED = 1e-3


def rail_exit_event(rail_length: float, elevation: float):
    """Zero when the distance travelled along the rail equals ``rail_length`` [m].

    The distance is s = x cos(theta_0) + z sin(theta_0) from the start
    position (motion is along the rail only, elevation theta_0 [rad]).
    """
    c, s = math.cos(elevation), math.sin(elevation)

    def event(t, y):
        return y[0] * c + y[1] * s - rail_length

    event.terminal = True
    event.direction = 1.0
    return event


def rail_stop_event():
    """Zero when the speed along the rail falls to :data:`RAIL_STOP_SPEED` (after burnout:
    the vehicle slides no further and never leaves the rail)."""

    def event(t, y):
        return y[2] - RAIL_STOP_SPEED

    event.terminal = True
    event.direction = -1.0
    return event


def apogee_event():
    """Zero when the vertical speed dz/dt = u sin(theta) - w cos(theta) falls through 0."""

    def event(t, y):
        return y[2] * math.sin(y[4]) - y[3] * math.cos(y[4])

    event.terminal = True
    event.direction = -1.0
    return event


#: Air speed [m/s] above which flying with the body axis past 90 deg from the air-relative
#: velocity ends the flight as tumbled (:func:`tumble_event`): well above the few m/s of a
#: tail slide at apogee, well below any rail-exit speed a vehicle is flown from.
TUMBLE_MIN_AIRSPEED = 5.0


def tumble_event(wind_at):
    """Zero when the air-relative velocity along the body axis, u_a = u - W cos(theta),
    falls through 0 while the air speed exceeds :data:`TUMBLE_MIN_AIRSPEED`: the angle of
    attack passes 90 deg, the vehicle flies broadside and then tail first.

    Past that point the coefficient tables (to 30 deg or so) say nothing, and a vehicle
    that is stable tail first (fins ahead of the cg) would settle at alpha = 180 deg,
    where the sign of the held end values flips every step; the flight ends here
    (status ``"tumbled"``). ``wind_at(z)`` is the horizontal wind W [m/s] at height z.
    Below the threshold air speed the function is held at +1 (no event).
    """
    threshold2 = TUMBLE_MIN_AIRSPEED * TUMBLE_MIN_AIRSPEED

    def event(t, y):
        wx = wind_at(y[1])
        c, s = math.cos(y[4]), math.sin(y[4])
        ua, wa = y[2] - wx * c, y[3] - wx * s
        if ua * ua + wa * wa <= threshold2:
            return 1.0
        return ua

    event.terminal = True
    event.direction = -1.0
    return event


def ground_event():
    """Zero when the altitude above the site falls through 0 (a flight that comes back
    down before its vertical speed changes sign, e.g. a near-horizontal launch)."""

    def event(t, y):
        return y[1]

    event.terminal = True
    event.direction = -1.0
    return event
