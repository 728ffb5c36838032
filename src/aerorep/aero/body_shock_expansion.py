"""Supersonic normal force of a pointed nose and its cylinder: second-order shock-expansion.

Slender-body theory gives a pointed nose C_N_alpha = 2 and a cylinder nothing at every
Mach number, (14.2-4). Faster than sound the air expands round the nose and the
shoulder and recovers toward free-stream pressure along the cylinder; at an angle
of attack it recovers unevenly round the body, so the cylinder carries lift too
and the nose's share differs from 2. Syvertson and Dennis's second-order
shock-expansion method [1]_ [2]_ computes that loading at alpha -> 0 for a
pointed body of revolution in an everywhere-supersonic flow:

1. the profile is replaced by straight elements tangent to it at x/L = 0, 0.1,
   ..., 1 of a curved nose (the report's own choice, footnote 9 of [1]_), one
   element for a cone or a cylinder; consecutive tangents meet at corners;
2. the first element is a cone: its flow is the Taylor-Maccoll solution
   ([3]_ eq. 177), :func:`cone_flow_taylor_maccoll`;
3. round each corner the flow turns by a Prandtl-Meyer expansion ([3]_ eqs.
   171c, 44), keeping the total pressure behind the tip shock;
4. along each element the surface pressure relaxes from its value behind the
   corner toward the pressure on the element's tangent cone ([1]_ eqs. 8, 9),
   p = p_c - (p_c - p_2) exp(-eta), eta = (dp/ds)_2 (x - x_2) / ((p_c - p_2) cos delta),
   with the gradient behind a corner from the one ahead of it ([1]_ eq. 4)
   (dp/ds)_2 = (B_2 / r)(Omega_1/Omega_2 sin delta_1 - sin delta_2)
               + (B_2 Omega_1)/(B_1 Omega_2) (dp/ds)_1,
   B = gamma p M^2 / (2 (M^2 - 1)) (eq. 6), Omega = A/A* (eq. 7);
5. the lifting pressure ("loading" Lambda, per radian) follows the same law
   ([1]_ eq. 19): Lambda = (1 - e^-eta) tan(delta) (dC_N/dalpha)_tc
   + (lambda_2/lambda_1) e^-eta Lambda_1, lambda = 2 gamma p / sin(2 mu) (eq. 5),
   with (dC_N/dalpha)_tc the tangent cone's slope (:func:`cone_normal_force_slope_kopal`);
   on a cylinder the tangent cone is the free stream and the loading decays to 0;
6. C_N_alpha = (2 pi / S) integral Lambda r dx and x_cp = integral Lambda r x dx /
   integral Lambda r dx ([1]_ eqs. 14, 21), integrated in closed form element by
   element and split among the body parts.

Validity ([1]_ Summary): pointed bodies, attached tip shock, supersonic flow
everywhere, Mach number over nose fineness M / f_n from 0.4 to 2, within about
+-0.2 per radian and +-0.2 calibre of the report's measurements; the slope at
alpha -> 0 only (the viscous cross-flow lift is added separately, (14.2-6)).
Where the gradient behind a corner points away from the tangent cone's pressure
(eta < 0, outside the method, [1]_ p. 13) the element is taken by the
generalized shock-expansion method the equations reduce to at eta = 0: constant
pressure and loading, no gradient passed on; a cylinder element that would need
this is refused. Compression corners (flares, a nose meeting its cylinder with a
negative slope) are refused. A nose whose tip is vertical (elliptical, power
n < 1, Haack) has no tip cone; aerorep starts it with the cone through the tip
and the profile at the first station x = L/10 (the chord of the first element
in place of its tangent: an approximation of aerorep's, of the size of the
method's own tangent-body discretization).

All functions take gamma = 1.4 (:data:`aerorep.constants.GAMMA_AIR`), the value
of the report's cone charts. Pressures are over the free-stream pressure.

References
----------
.. [1] C. A. Syvertson and D. H. Dennis, "A second-order shock-expansion method
   applicable to bodies of revolution near zero lift", NACA TN 3527, 1956
   (also NACA Report 1328, 1957).
.. [2] The same method as implemented and checked against TN 3527 and the
   Arcas Robin tunnel by the hpr-sim project (nrdptel/hpr-sim,
   crates/hpr-aero/src/shock_expansion.rs, docs/physics/aero.md), read for the
   method and its published numbers; no code is taken from it.
.. [3] Ames Research Staff, "Equations, tables, and charts for compressible
   flow", NACA Report 1135, 1953.
.. [4] Z. Kopal, "Tables of supersonic flow around yawing cones", MIT Technical
   Report 3, 1947, as plotted in [1]_ Fig. 2; J. L. Sims, "Tables for
   supersonic flow around right circular cones at small angle of attack",
   NASA SP-3007, 1964 (the same theory, Table 2).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp
from scipy.interpolate import PchipInterpolator
from scipy.optimize import brentq

from aerorep.constants import GAMMA_AIR
from aerorep.errors import InputError
from aerorep.vehicle.geometry import Body, Nose, Transition, Tube

_G = GAMMA_AIR
_G1 = 0.5 * (GAMMA_AIR - 1.0)
_EXPONENT = GAMMA_AIR / (GAMMA_AIR - 1.0)

#: Straight elements of the tangent body per curved nose: tangents at x/L = 0, 0.1, ..., 1
#: (Syvertson & Dennis [1]_, footnote 9: "in all applications of the present method to
#: curved bodies"; hpr-sim [2]_ finds 4 times as many move the report's ogive-cylinders by
#: under 0.01 per radian).
ELEMENTS_PER_NOSE = 10
#: Lowest Mach number over nose fineness of the method's stated validity, M / f_n = 0.4
#: ([1]_ Summary, p. 1); its upper end, 2, is not enforced.
MIN_MACH_OVER_FINENESS = 0.4

#: Half-angles of :data:`CONE_SLOPES` [deg].
CONE_ANGLES_DEG = np.array([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0,
                            14.0, 16.0, 18.0, 20.0, 22.0, 24.0, 25.0, 27.5, 30.0])
#: Mach numbers of the rows of :data:`CONE_SLOPES`.
CONE_MACHS = np.array([3.0, 4.0, 5.0, 6.0, 8.0, 10.0])
#: Normal-force slope dC_N/dalpha of a cone at alpha -> 0, per radian on its base area
#: (Kopal's first-order yawing-cone theory [4]_): TN 3527 Fig. 2 up to 24 deg as read by
#: the hpr-sim project off a 400-dpi render to about +-0.001 (+-0.0025 below 3 deg), and
#: Sims's Table 2 at 25, 27.5 and 30 deg (the same theory), as tabulated there [2]_.
#: The chart starts at Mach 3; below it the Mach 3 row is held (Sims's tables, from
#: Mach 1.5, differ from that by -1.1 % to +2.2 % at Mach 1.5, hpr-sim's comparison).
CONE_SLOPES = np.array([
    [2.000, 1.976, 1.953, 1.931, 1.911, 1.892, 1.874, 1.858, 1.843, 1.831, 1.820, 1.810, 1.799,
     1.776, 1.750, 1.721, 1.687, 1.648, 1.605, 1.5798551, 1.5174588, 1.4497109],
    [2.000, 1.963, 1.935, 1.912, 1.893, 1.877, 1.865, 1.856, 1.849, 1.844, 1.838, 1.831, 1.823,
     1.805, 1.782, 1.753, 1.718, 1.678, 1.634, 1.6096523, 1.5454397, 1.4756774],
    [2.000, 1.958, 1.927, 1.904, 1.885, 1.873, 1.865, 1.863, 1.863, 1.862, 1.859, 1.853, 1.847,
     1.828, 1.805, 1.775, 1.740, 1.699, 1.652, 1.6272149, 1.5613461, 1.4900257],
    [2.000, 1.950, 1.917, 1.890, 1.878, 1.874, 1.874, 1.876, 1.879, 1.880, 1.877, 1.872, 1.865,
     1.847, 1.822, 1.790, 1.754, 1.713, 1.666, 1.6381839, 1.5710540, 1.4986224],
    [2.000, 1.926, 1.891, 1.883, 1.884, 1.890, 1.899, 1.904, 1.907, 1.908, 1.905, 1.899, 1.891,
     1.870, 1.843, 1.811, 1.771, 1.727, 1.678, 1.6503536, 1.5816157, 1.5078364],
    [2.000, 1.904, 1.885, 1.887, 1.897, 1.908, 1.916, 1.921, 1.924, 1.924, 1.921, 1.916, 1.907,
     1.884, 1.855, 1.819, 1.779, 1.734, 1.684, 1.6564935, 1.5868584, 1.5123524],
])

#: Points of the shock-angle sweep of :func:`_cone_table`, spaced as u^3 in theta_s - mu
#: (the cone angle grows about as (theta_s - mu)^(1/4) from the Mach angle, so the points
#: fall about evenly in cone angle): surface pressure and Mach number interpolate to 2e-4
#: of the exact solution up to 30 deg or 95 % of the detachment angle (unit tests).
_SWEEP_POINTS = 24
#: Smallest and largest theta_s - mu of the sweep, as fractions of (pi/2 - mu) [-]: 1e-7
#: gives cones of about 0.5 deg (below it, linearized theory); the sweep stops past the
#: detachment (largest) cone angle.
_SWEEP_RANGE = (1e-7, 0.999)
#: Exponent of the sweep's spacing (see :data:`_SWEEP_POINTS`).
_SWEEP_POWER = 3.0
#: Extra points, geometric in theta_s - mu, between the sweep's first two (cones of about
#: 0.5 to 2 deg), where the pressure rises fastest with the angle.
_SLENDER_POINTS = 4
#: Points of linearized slender-cone theory between 0 and the sweep's first cone.
_LINEAR_POINTS = 3
#: Tolerances of the single Taylor-Maccoll integration (DOP853, :func:`_cone_behind_shock`);
#: the solutions change by under 1e-6 against 1e-10.
_TM_RTOL, _TM_ATOL = 1e-9, 1e-12
#: Steps of the tables' Taylor-Maccoll integration (:func:`_taylor_maccoll_sweep`), in
#: sigma = ln(theta_s / theta): h = min(_TM_GROWTH (sigma + sigma_0), _TM_MAX_STEP,
#: _TM_MAX_DTHETA / theta), sigma_0 = D_0 / theta_s the width of the layer behind a weak
#: shock over which D = b - V_theta^2 (0 on the Mach cone) grows from its value D_0 at the
#: shock; so the steps grow geometrically (10 % a step) from the shock, and are at most 0.1
#: in ln(theta) near the axis (slender cones) and 0.025 rad in theta (strong shocks); about
#: 260 steps for the weakest shock. Fourth order: with twice the steps the error falls 15
#: times, with half it rises 13 times (to 4e-7).
_TM_GROWTH, _TM_MAX_STEP, _TM_MAX_DTHETA = 0.1, 0.1, 0.025
#: theta [rad] where an integration that has not met a cone stops (the end of
#: :func:`_cone_behind_shock`'s), and a bound on the steps.
_TM_FLOOR, _TM_MAX_STEPS = 1e-9, 5000
#: Newton iterations of the last step's landing on V_theta = 0 (each an RK4 step from the
#: step's start, quadratically convergent from the linear guess).
_TM_LANDINGS = 3
#: Mach numbers whose cone tables :data:`_CONE_TABLES` keeps (the oldest are dropped).
_CONE_CACHE_SIZE = 512


class ShockExpansionNotApplicable(ValueError):
    """The body, at this Mach number, is outside the second-order shock-expansion method."""


# -- gas dynamics (NACA Report 1135) -------------------------------------------------------------
def prandtl_meyer_angle(mach) -> np.ndarray:
    """Prandtl-Meyer function nu(M) [rad], NACA Report 1135 eq. 171c, M >= 1, gamma = 1.4.

    nu = sqrt((g+1)/(g-1)) atan(sqrt((g-1)(M^2-1)/(g+1))) - atan(sqrt(M^2-1)).
    """
    m = np.asarray(mach, dtype=float)
    b = np.sqrt(np.maximum(m * m - 1.0, 0.0))
    k = math.sqrt((_G + 1.0) / (_G - 1.0))
    return k * np.arctan(b / k) - np.arctan(b)


def prandtl_meyer_mach(nu: float) -> float:
    """Inverse of :func:`prandtl_meyer_angle`: the Mach number [-] whose nu is ``nu`` [rad]."""
    if nu <= 0.0:
        return 1.0
    nu_max = 0.5 * math.pi * (math.sqrt((_G + 1.0) / (_G - 1.0)) - 1.0)
    if nu >= nu_max:
        raise ShockExpansionNotApplicable("the expansion turns past the vacuum limit")
    hi = 2.0
    while prandtl_meyer_angle(hi) < nu:
        hi *= 2.0
    return brentq(lambda m: float(prandtl_meyer_angle(m)) - nu, 1.0, hi, xtol=1e-14, rtol=1e-15)


def _total_over_static(mach):
    return (1.0 + _G1 * np.asarray(mach, dtype=float) ** 2) ** _EXPONENT


def _mach_from_pressure(total: float, pressure: float) -> float:
    """Isentropic Mach number where the static pressure is ``pressure`` (same units as total)."""
    m2 = ((total / pressure) ** (1.0 / _EXPONENT) - 1.0) / _G1
    if not (np.isfinite(m2) and m2 > 1.0):
        raise ShockExpansionNotApplicable("the surface flow is not supersonic")
    return math.sqrt(m2)


def _area_ratio(mach: float) -> float:
    """A/A* of isentropic flow, NACA Report 1135 eq. 80 ([1]_ eq. 7's Omega)."""
    return ((1.0 + _G1 * mach * mach) / (0.5 * (_G + 1.0))) ** (
        0.5 * (_G + 1.0) / (_G - 1.0)) / mach


def _b_factor(pressure: float, mach: float) -> float:
    """B = gamma p M^2 / (2 (M^2 - 1)), [1]_ eq. 6."""
    return _G * pressure * mach * mach / (2.0 * (mach * mach - 1.0))


def _lambda_factor(pressure: float, mach: float) -> float:
    """lambda = 2 gamma p / sin(2 mu) = gamma p M^2 / sqrt(M^2 - 1), [1]_ eq. 5."""
    return _G * pressure * mach * mach / math.sqrt(mach * mach - 1.0)


def _normal_shock_total_pressure_ratio(normal_mach):
    """p_t2 / p_t1 across a normal shock, NACA Report 1135 eq. 99."""
    n2 = np.asarray(normal_mach, dtype=float) ** 2
    return (((_G + 1.0) * n2 / ((_G - 1.0) * n2 + 2.0)) ** _EXPONENT
            * ((_G + 1.0) / (2.0 * _G * n2 - (_G - 1.0))) ** (1.0 / (_G - 1.0)))


# -- Taylor-Maccoll cone flow ----------------------------------------------------------------------
def _taylor_maccoll(theta, y):
    vr, vt = y
    b = _G1 * (1.0 - vr * vr - vt * vt)
    return [vt, (vt * vt * vr - b * (2.0 * vr + vt / math.tan(theta))) / (b - vt * vt)]


def _surface(theta, y):
    return y[1]


_surface.terminal = True
_surface.direction = 1.0


def _cone_behind_shock(mach: float, shock: float) -> tuple[float, float, float]:
    """Cone half-angle [rad], surface Mach number and p_c / p_inf of the conical shock ``shock``.

    The Taylor-Maccoll equation (NACA Report 1135 eq. 177) in V/V_max, started behind the
    oblique shock (eqs. 138, 148-153) and integrated toward the axis until V_theta = 0.
    """
    normal = mach * math.sin(shock)
    n2 = normal * normal
    normal_after = math.sqrt((1.0 + _G1 * n2) / (_G * n2 - _G1))
    deflection = math.atan(2.0 / math.tan(shock) * (n2 - 1.0)
                           / (mach * mach * (_G + math.cos(2.0 * shock)) + 2.0))
    mach_after = normal_after / math.sin(shock - deflection)
    speed = (2.0 / ((_G - 1.0) * mach_after**2) + 1.0) ** -0.5
    start = [speed * math.cos(shock - deflection), -speed * math.sin(shock - deflection)]
    sol = solve_ivp(_taylor_maccoll, (shock, 1e-9), start, method="DOP853", events=_surface,
                    rtol=_TM_RTOL, atol=_TM_ATOL)
    if not sol.t_events[0].size:
        raise ShockExpansionNotApplicable("the Taylor-Maccoll integration did not reach a cone")
    angle = float(sol.t_events[0][0])
    vr = float(sol.y_events[0][0][0])
    surface_mach = math.sqrt(vr * vr / (_G1 * (1.0 - vr * vr)))
    pressure = float(_normal_shock_total_pressure_ratio(normal) * _total_over_static(mach)
                     / _total_over_static(surface_mach))
    return angle, surface_mach, pressure


@dataclass(frozen=True, slots=True)
class ConeFlow:
    """Flow over a cone at zero angle of attack (the weak, attached solution).

    Attributes
    ----------
    shock_angle : float   Conical shock angle [rad].
    surface_mach : float  Mach number on the surface [-].
    pressure_ratio : float  Surface pressure over the free stream's, p_c / p_inf [-].
    """

    shock_angle: float
    surface_mach: float
    pressure_ratio: float


def cone_flow_taylor_maccoll(mach: float, half_angle: float) -> ConeFlow:
    """Flow over a cone at zero incidence by the Taylor-Maccoll equation (NACA Report 1135 eq. 177).

    Parameters
    ----------
    mach : float
        Free-stream Mach number, > 1 [-].
    half_angle : float
        Cone half-angle [rad], 0 up to the detachment angle.

    Returns
    -------
    ConeFlow
        The weak solution: the shock angle is found (Brent) so that the integration from
        the shock meets the surface at ``half_angle``. A 0 deg cone is the free stream;
        below about 0.5 deg, where the integration from so weak a shock is unreliable,
        linearized slender-cone theory with the shock on the Mach angle (see
        :func:`_cone_table`).

    Raises
    ------
    ShockExpansionNotApplicable
        The shock is detached (``half_angle`` beyond the largest attached cone).
    """
    if not mach > 1.0:
        raise InputError("a cone's supersonic flow needs Mach > 1", key="mach")
    mu = math.asin(1.0 / mach)
    if half_angle <= 0.0:
        return ConeFlow(mu, mach, 1.0)
    table = _cone_table(float(mach))
    if half_angle > table.max_angle:
        raise ShockExpansionNotApplicable(
            f"a {math.degrees(half_angle):.2f} deg cone at Mach {mach:g} has a detached shock")
    first = _LINEAR_POINTS + 1  # the first Taylor-Maccoll row of the table
    if half_angle <= table.angle[first]:  # slender cones: linearized theory (see _cone_table)
        return ConeFlow(mu, float(table.mach_of(half_angle)), float(table.pressure_of(half_angle)))
    # bracket the shock angle between two sweep points and solve exactly
    i = int(np.searchsorted(table.angle, half_angle))
    lo, hi = table.shock[i - 1], table.shock[min(i, table.shock.size - 1)]
    shock = brentq(lambda s: _cone_behind_shock(mach, s)[0] - half_angle, lo, hi,
                   xtol=1e-13, rtol=1e-13)
    _, surface_mach, pressure = _cone_behind_shock(mach, shock)
    return ConeFlow(shock, surface_mach, pressure)


@dataclass(frozen=True, slots=True)
class _ConeTable:
    angle: np.ndarray          # cone half-angles [rad], increasing, from 0
    shock: np.ndarray          # shock angles [rad]
    surface_mach: np.ndarray
    pressure: np.ndarray       # p_c / p_inf
    max_angle: float           # largest attached cone reached by the sweep [rad]
    pressure_of: PchipInterpolator
    mach_of: PchipInterpolator


def _sweep_shocks(mach: float) -> np.ndarray:
    """Shock angles [rad] of :func:`_cone_table`'s sweep at Mach ``mach`` (> 1), increasing."""
    mu = math.asin(1.0 / mach)
    lo, hi = _SWEEP_RANGE
    span = 0.5 * math.pi - mu
    u = np.linspace(lo ** (1.0 / _SWEEP_POWER), hi ** (1.0 / _SWEEP_POWER), _SWEEP_POINTS)
    slender = np.geomspace(lo, u[1] ** _SWEEP_POWER, _SLENDER_POINTS + 1)[1:-1]
    excess = span * np.concatenate(([lo], slender, u[1:] ** _SWEEP_POWER))
    return mu + excess


def _tm_frame(v1, theta):
    """theta, the free stream's V_r and -V_theta there, and cot theta (for :func:`_tm_slopes`)."""
    c = np.cos(theta)
    s = np.sin(theta)
    return theta, v1 * c, v1 * s, c / s


def _tm_slopes(frame, er, et):
    """Taylor-Maccoll right-hand side about the free stream, d/d sigma, sigma = -ln(theta).

    With V = V_inf (cos theta, -sin theta) + (er, et) (the free stream in V/V_max solves
    NACA Report 1135 eq. 177 exactly), eq. 177 becomes d er/d theta = et,
    d et/d theta = (V_theta^2 er - b (2 er + et cot theta)) / D, b = (gamma-1)/2 (1 - V^2),
    D = b - V_theta^2. ``frame`` is :func:`_tm_frame` at theta. Returns d er/d sigma,
    d et/d sigma, D and V_theta.
    """
    theta, free_r, free_t, cot = frame
    vr = free_r + er
    vt = et - free_t
    vt2 = vt * vt
    b = _G1 * (1.0 - vr * vr - vt2)
    d = b - vt2
    return -theta * et, theta * (b * (2.0 * er + et * cot) - vt2 * er) / d, d, vt


def _tm_step(v1, theta, h, er, et, k1r, k1t):
    """One classical RK4 step of :func:`_tm_slopes` from ``theta`` over ``h`` in sigma.

    Returns the frame at the step's end and er, et there.
    """
    half = _tm_frame(v1, theta * np.exp(-0.5 * h))
    end = _tm_frame(v1, theta * np.exp(-h))
    hh = 0.5 * h
    k2r, k2t, _, _ = _tm_slopes(half, er + hh * k1r, et + hh * k1t)
    k3r, k3t, _, _ = _tm_slopes(half, er + hh * k2r, et + hh * k2t)
    k4r, k4t, _, _ = _tm_slopes(end, er + h * k3r, et + h * k3t)
    h6 = h / 6.0
    return (end, er + h6 * (k1r + 2.0 * (k2r + k3r) + k4r),
            et + h6 * (k1t + 2.0 * (k2t + k3t) + k4t))


def _taylor_maccoll_sweep(mach, shock) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cone half-angle [rad], surface Mach number and p_c / p_inf behind many conical shocks.

    The flow of :func:`_cone_behind_shock` for every pair of ``mach`` and ``shock``
    (broadcast, flattened), all integrated at once: the Taylor-Maccoll equation (NACA
    Report 1135 eq. 177) started behind the oblique shock (eqs. 138, 148-153), written for
    the departure (er, et) from the free stream (which solves it exactly, so the steps'
    error scales with the departure: a slender cone's flow is a small one) in
    sigma = ln(theta_s / theta), by classical fourth-order Runge-Kutta over flattened
    arrays, on the steps of :data:`_TM_GROWTH` (each trajectory its own: fine behind a weak
    shock, whose start lies near the equation's singular line D = 0, the Mach cone; uniform
    in ln(theta) near the axis). A trajectory stops in the step where V_theta turns >= 0;
    the crossing is then found by Newton's method on RK4 steps over part of that step from
    its start (the cone, V_theta = 0, and V_r there, which is stationary in theta at the
    cone). At every sweep point of :func:`_cone_table` from Mach 1.05 to 20, within 3.1e-8
    rad of the cone angle and 2.4e-8 and 3.8e-8 of the surface Mach number and pressure
    of a converged solution (the median of DOP853 at rtol 1e-12 and 2e-14, LSODA at 1e-14
    and Radau at 1e-13); :func:`_cone_behind_shock` (rtol 1e-9) is within 1e-8 of it from
    theta_s - mu = 2e-3 (pi/2 - mu) on, but misses it by up to 2.4e-5 rad and 8e-5 in
    the pressure on the weaker shocks, whose solutions are so sensitive to their start
    near the singular line that the adaptive steps' error is amplified up to 1e4 times.

    A trajectory that leaves the physical states (D <= 0, NaN) or reaches theta =
    :data:`_TM_FLOOR` without meeting a cone, or the shock relations themselves, give NaN:
    where :func:`_cone_behind_shock` raises.
    """
    mach, shock = (a.ravel() for a in np.broadcast_arrays(np.asarray(mach, dtype=float),
                                                          np.asarray(shock, dtype=float)))
    n = shock.size
    angle = np.full(n, np.nan)
    speed_r = np.full(n, np.nan)
    with np.errstate(all="ignore"):
        normal = mach * np.sin(shock)
        n2 = normal * normal
        normal_after = np.sqrt((1.0 + _G1 * n2) / (_G * n2 - _G1))
        deflection = np.arctan(2.0 / np.tan(shock) * (n2 - 1.0)
                               / (mach * mach * (_G + np.cos(2.0 * shock)) + 2.0))
        turned = shock - deflection
        mach_after = normal_after / np.sin(turned)
        speed = (2.0 / ((_G - 1.0) * mach_after**2) + 1.0) ** -0.5
        v1 = (2.0 / ((_G - 1.0) * mach * mach) + 1.0) ** -0.5  # free stream, V/V_max
        er = speed * np.cos(turned) - v1 * np.cos(shock)
        et = v1 * np.sin(shock) - speed * np.sin(turned)
        th = shock.copy()
        k1r, k1t, d0, vt = _tm_slopes(_tm_frame(v1, th), er, et)
        sigma0 = d0 / shock
        sigma_end = np.log(shock / _TM_FLOOR)
        ok = (np.isfinite(k1r) & np.isfinite(k1t) & (d0 > 0.0) & (vt < 0.0)
              & (shock > 0.0) & (shock < 0.5 * math.pi))
        idx = np.nonzero(ok)[0]
        v1, th, er, et, k1r, k1t, vt, sigma0, sigma_end = (
            a[idx] for a in (v1, th, er, et, k1r, k1t, vt, sigma0, sigma_end))
        sigma = np.zeros(idx.size)
        crossed = []  # per step: (indices, theta, h, er, et, k1r, k1t, V_theta before/after)
        for _ in range(_TM_MAX_STEPS):
            if not idx.size:
                break
            h = np.minimum(np.minimum(_TM_GROWTH * (sigma + sigma0), _TM_MAX_STEP),
                           _TM_MAX_DTHETA / th)
            end, er1, et1 = _tm_step(v1, th, h, er, et, k1r, k1t)
            n1r, n1t, d1, vt1 = _tm_slopes(end, er1, et1)
            th1 = end[0]
            sigma1 = sigma + h
            bad = ~((d1 > 0.0) & np.isfinite(n1r) & np.isfinite(n1t)) | (sigma1 > sigma_end)
            cross = (vt1 >= 0.0) & ~bad
            if cross.any():
                i = np.nonzero(cross)[0]
                crossed.append((idx[i], v1[i], th[i], h[i], er[i], et[i], k1r[i], k1t[i],
                                vt[i], vt1[i]))
            go = ~(cross | bad)
            if go.all():
                th, er, et, k1r, k1t, vt, sigma = th1, er1, et1, n1r, n1t, vt1, sigma1
            else:
                idx, v1, sigma0, sigma_end = idx[go], v1[go], sigma0[go], sigma_end[go]
                th, er, et, k1r, k1t, vt, sigma = (
                    a[go] for a in (th1, er1, et1, n1r, n1t, vt1, sigma1))
        if crossed:
            i, v1, th, h, er, et, k1r, k1t, before, after = (
                np.concatenate(c) for c in zip(*crossed))
            part = before / (before - after)  # V_theta linear in the step: first guess
            for _ in range(_TM_LANDINGS):
                end, erc, etc = _tm_step(v1, th, part * h, er, et, k1r, k1t)
                _, dt, _, vtc = _tm_slopes(end, erc, etc)
                rate = dt + end[1] * end[0]  # d V_theta / d sigma
                part = np.clip(part - vtc / (rate * h), 0.0, 1.0)
            end, erc, _ = _tm_step(v1, th, part * h, er, et, k1r, k1t)
            angle[i] = end[0]
            speed_r[i] = end[1] + erc
        surface_mach = np.sqrt(speed_r * speed_r / (_G1 * (1.0 - speed_r * speed_r)))
        pressure = (_normal_shock_total_pressure_ratio(normal) * _total_over_static(mach)
                    / _total_over_static(surface_mach))
    return angle, surface_mach, pressure


def _build_cone_table(mach: float, shock: np.ndarray, angle: np.ndarray,
                      surface_mach: np.ndarray, pressure: np.ndarray) -> _ConeTable | None:
    """:func:`_cone_table` from its sweep's solutions (None if there is no attached cone)."""
    rows = []
    for j in range(shock.size):
        if not (np.isfinite(angle[j]) and np.isfinite(surface_mach[j])
                and np.isfinite(pressure[j])):
            break  # where _cone_behind_shock raises
        if rows and angle[j] <= rows[-1][0]:  # past the largest cone: the strong branch follows
            break
        rows.append((float(angle[j]), float(shock[j]), float(surface_mach[j]),
                     float(pressure[j])))
    if not rows:
        return None
    mu = math.asin(1.0 / mach)
    beta = math.sqrt(mach * mach - 1.0)
    total = float(_total_over_static(mach))
    first = rows[0][0]
    linear = [(0.0, mu, mach, 1.0)]
    for j in range(1, _LINEAR_POINTS + 1):
        d = first * j / (_LINEAR_POINTS + 1)
        p = 1.0 + 0.5 * _G * mach * mach * d * d * (2.0 * math.log(2.0 / (beta * d)) - 1.0)
        linear.append((d, mu, _mach_from_pressure(total, p), p))
    a, s, m, p = (np.array(col) for col in zip(*(linear + rows)))
    return _ConeTable(a, s, m, p, float(a[-1]), PchipInterpolator(a, p), PchipInterpolator(a, m))


#: Cone tables by Mach number (:func:`cone_tables`); None where no cone flow is attached.
_CONE_TABLES: dict[float, _ConeTable | None] = {}


def cone_tables(machs) -> tuple[_ConeTable | None, ...]:
    """The cone tables (:func:`_cone_table`) of the Mach numbers ``machs``, cached.

    Those not cached yet are computed together, all their sweeps' shock angles in one
    vectorized integration (:func:`_taylor_maccoll_sweep`): call it first with every Mach
    number a computation needs. None for a Mach number without an attached cone flow
    (M <= 1, or so near 1 that even the sweep's weakest shock fails).
    """
    keys = [float(m) for m in np.asarray(machs, dtype=float).ravel()]
    new = {k: None for k in keys if k not in _CONE_TABLES}
    valid = [k for k in new if k > 1.0]
    if valid:
        shocks = [_sweep_shocks(k) for k in valid]
        sizes = [s.size for s in shocks]
        solved = _taylor_maccoll_sweep(np.repeat(valid, sizes), np.concatenate(shocks))
        bounds = np.cumsum([0] + sizes)
        for k, s, a, b in zip(valid, shocks, bounds[:-1], bounds[1:]):
            new[k] = _build_cone_table(k, s, *(col[a:b] for col in solved))
    out = tuple(new[k] if k in new else _CONE_TABLES[k] for k in keys)
    _CONE_TABLES.update(new)
    for old in list(_CONE_TABLES)[:max(len(_CONE_TABLES) - _CONE_CACHE_SIZE, 0)]:
        del _CONE_TABLES[old]
    return out


def _cone_table(mach: float) -> _ConeTable:
    """Cone flows at Mach ``mach`` for a sweep of shock angles, up to detachment (cached).

    The Taylor-Maccoll solutions behind :data:`_SWEEP_POINTS` (+ :data:`_SLENDER_POINTS`)
    shock angles from the Mach angle toward 90 deg, integrated together by
    :func:`_taylor_maccoll_sweep` (classical RK4 on NACA Report 1135 eq. 177; within 4e-8
    rad of the cone angle and 4e-8 of the surface Mach number and pressure), up to
    the largest cone the sweep reaches (the attached, weak branch; the sweep stops where
    the cone angle first falls, or a solution fails). :func:`cone_tables` computes many
    Mach numbers' at once.

    Below the sweep's first cone (about 0.5 deg) the start behind so weak a shock is too near
    the Taylor-Maccoll equation's singular line to integrate reliably; there the flow is
    linearized slender-cone theory's, C_p = d^2 (2 ln(2 / (beta d)) - 1) (slender-body theory
    of a cone, H. Ashley and M. Landahl, "Aerodynamics of Wings and Bodies", 1965, ch. 6;
    within 3 % of the exact C_p at 0.5 to 1 deg, unit tests), with the surface Mach number
    isentropic from the free stream.
    """
    table = _CONE_TABLES.get(mach)
    if table is None:
        table = cone_tables((mach,))[0]
        if table is None:
            raise ShockExpansionNotApplicable(f"no attached cone flow at Mach {mach:g}")
    return table


def cone_pressure_ratio(mach: float, half_angle: float) -> float:
    """p_c / p_inf on a cone of ``half_angle`` [rad] at ``mach`` (Taylor-Maccoll, tabulated).

    Interpolated (monotone cubic in the half-angle) in a sweep of Taylor-Maccoll solutions
    per Mach number (:func:`_cone_table`, cached; :func:`cone_tables` for many Mach numbers
    at once); agrees with :func:`cone_flow_taylor_maccoll` to 2e-4 up to 30 deg.
    """
    table = _cone_table(float(mach))
    if half_angle > table.max_angle:
        raise ShockExpansionNotApplicable(
            f"a {math.degrees(half_angle):.2f} deg cone at Mach {mach:g} has a detached shock")
    return float(table.pressure_of(max(half_angle, 0.0)))


def cone_surface_mach(mach: float, half_angle: float) -> float:
    """Surface Mach number on a cone of ``half_angle`` [rad] at ``mach``.

    Tabulated and interpolated as :func:`cone_pressure_ratio`.
    """
    table = _cone_table(float(mach))
    if half_angle > table.max_angle:
        raise ShockExpansionNotApplicable(
            f"a {math.degrees(half_angle):.2f} deg cone at Mach {mach:g} has a detached shock")
    return float(table.mach_of(max(half_angle, 0.0)))


def cone_normal_force_slope_kopal(mach: float, half_angle: float) -> float:
    """Normal-force slope of a cone at alpha -> 0 [1/rad on its base area], TN 3527 Fig. 2.

    Kopal's first-order yawing-cone theory [4]_ in :data:`CONE_SLOPES`, bilinear in
    half-angle and Mach number; the Mach 3 row below Mach 3 and the Mach 10 row above 10.
    2 at a vanishing cone (slender-body theory), 1.8 to 1.9 for 5 to 12 deg cones.

    Raises
    ------
    ShockExpansionNotApplicable
        ``half_angle`` beyond the table's 30 deg.
    """
    degrees = math.degrees(half_angle)
    if degrees > CONE_ANGLES_DEG[-1] + 1e-9:
        raise ShockExpansionNotApplicable(f"a {degrees:.2f} deg tangent cone is past the "
                                          f"cone tables' {CONE_ANGLES_DEG[-1]:g} deg")
    degrees = min(max(degrees, 0.0), CONE_ANGLES_DEG[-1])
    m = min(max(float(mach), CONE_MACHS[0]), CONE_MACHS[-1])
    rows = np.array([np.interp(degrees, CONE_ANGLES_DEG, row) for row in CONE_SLOPES])
    return float(np.interp(m, CONE_MACHS, rows))


# -- the tangent body -----------------------------------------------------------------------------
@dataclass(frozen=True, slots=True)
class _Element:
    x: float       # axial station of the element's start (corner) [m]
    r: float       # radius there [m]
    angle: float   # angle to the axis [rad]


def _nose_elements(nose: Nose) -> list[_Element]:
    """Straight elements of the tangent body of ``nose`` ([1]_ sketch (a), footnote 9)."""
    length = nose.length
    if getattr(nose, "shape", None) == "conical":
        return [_Element(0.0, 0.0, math.atan(nose.aft_radius / length))]
    xs = np.linspace(0.0, length, ELEMENTS_PER_NOSE + 1)
    rs = np.asarray(nose.radius(xs), dtype=float)
    slopes = np.asarray(nose.radius_slope(xs), dtype=float)
    lines = []  # (x, r, slope) of each straight line
    if not np.isfinite(slopes[0]) or slopes[0] <= 0.0:
        lines.append((0.0, 0.0, rs[1] / xs[1]))  # chord of the first station (vertical tip)
        start = 1
    else:
        start = 0
    lines += [(float(xs[i]), float(rs[i]), float(slopes[i])) for i in range(start, xs.size)]
    elements = [_Element(0.0, 0.0, math.atan(lines[0][2]))]
    previous = lines[0]
    for line in lines[1:]:
        (x0, r0, t0), (x1, r1, t1) = previous, line
        if t1 > t0 * (1.0 + 1e-12) + 1e-15:
            raise ShockExpansionNotApplicable("the nose's slope rises: a compression corner")
        if t0 - t1 <= 1e-12 * max(abs(t0), 1.0):
            continue  # the same line
        xc = (r1 - r0 + t0 * x0 - t1 * x1) / (t0 - t1)
        rc = r0 + t0 * (xc - x0)
        if not (elements[-1].x < xc <= x1 * (1.0 + 1e-12)):
            raise ShockExpansionNotApplicable("the tangent body's corners are out of order")
        elements.append(_Element(float(xc), float(rc), math.atan(t1)))
        previous = line
    if nose.radius_slope(length) < 0.0:
        raise ShockExpansionNotApplicable("the nose meets its base with a negative slope")
    return elements


# -- element integrals ----------------------------------------------------------------------------
def _exp_moments(k: float, a: float, b: float) -> tuple[float, float, float]:
    """J_n = integral from a to b of xi^n exp(-k xi) d xi for n = 0, 1, 2 (k >= 0)."""
    def prim(xi: float) -> tuple[float, float, float]:
        u = k * xi
        if u < 1.0:  # series: xi^(n+1) sum (-u)^j / (j! (n + j + 1))
            out = [0.0, 0.0, 0.0]
            term = 1.0
            for j in range(40):
                for n in range(3):
                    out[n] += term / (n + j + 1)
                term *= -u / (j + 1)
            return out[0] * xi, out[1] * xi**2, out[2] * xi**3
        e = math.exp(-u)
        return ((1.0 - e) / k, (1.0 - e * (1.0 + u)) / k**2,
                (2.0 - e * (u * u + 2.0 * u + 2.0)) / k**3)

    pa, pb = prim(a), prim(b)
    return pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]


@dataclass(frozen=True, slots=True)
class _ElementFlow:
    """Loading along one element: Lambda = target + (start - target) exp(-rate (x - x0))."""

    x: float
    r: float
    angle: float
    x_end: float
    target: float
    start: float
    rate: float

    def lift_and_moment(self, a: float, b: float) -> tuple[float, float]:
        """integral of Lambda r dx and of Lambda r x dx over absolute [a, b] within the element."""
        lo, hi = max(a, self.x) - self.x, min(b, self.x_end) - self.x
        if hi <= lo:
            return 0.0, 0.0
        t = math.tan(self.angle)
        p0, p1, p2 = hi - lo, 0.5 * (hi**2 - lo**2), (hi**3 - lo**3) / 3.0
        j0, j1, j2 = _exp_moments(self.rate, lo, hi)
        c0, c1, c2 = self.r * self.x, self.r + t * self.x, t  # r x = c0 + c1 xi + c2 xi^2
        d = self.start - self.target
        lift = self.target * (self.r * p0 + t * p1) + d * (self.r * j0 + t * j1)
        moment = self.target * (c0 * p0 + c1 * p1 + c2 * p2) + d * (c0 * j0 + c1 * j1 + c2 * j2)
        return lift, moment


def _march(elements: list[_Element], end: float, mach: float) -> list[_ElementFlow]:
    """The second-order shock-expansion march over ``elements`` up to ``end`` [m] at ``mach``."""
    tip = elements[0]
    table = _cone_table(float(mach))
    if tip.angle > table.max_angle:
        raise ShockExpansionNotApplicable(
            f"the {math.degrees(tip.angle):.2f} deg tip cone at Mach {mach:g} has a detached "
            "shock")
    p = float(table.pressure_of(tip.angle))
    m = float(table.mach_of(tip.angle))
    if m <= 1.0:
        raise ShockExpansionNotApplicable("the flow on the tip cone is subsonic")
    total = p * float(_total_over_static(m))
    gradient = 0.0
    load = math.tan(tip.angle) * cone_normal_force_slope_kopal(mach, tip.angle)
    bounds = [e.x for e in elements[1:]] + [end]
    flows = [_ElementFlow(tip.x, tip.r, tip.angle, bounds[0], load, load, 0.0)]
    angle = tip.angle
    for element, x_end in zip(elements[1:], bounds[1:]):
        turn = angle - element.angle
        if turn < 0.0:
            raise ShockExpansionNotApplicable("a compression corner")
        m2 = prandtl_meyer_mach(float(prandtl_meyer_angle(m)) + turn)
        p2 = total / float(_total_over_static(m2))
        b1, b2 = _b_factor(p, m), _b_factor(p2, m2)
        o1, o2 = _area_ratio(m), _area_ratio(m2)
        gradient2 = (b2 / element.r) * (o1 / o2 * math.sin(angle) - math.sin(element.angle)) \
            + b2 * o1 / (b1 * o2) * gradient  # [1]_ eq. 4
        load2 = _lambda_factor(p2, m2) / _lambda_factor(p, m) * load
        if element.angle > 0.0:
            cone_p = cone_pressure_ratio(mach, element.angle)
            target = math.tan(element.angle) * cone_normal_force_slope_kopal(mach, element.angle)
        else:  # a cylinder: its tangent cone is the free stream
            cone_p, target = 1.0, 0.0
        gap = cone_p - p2
        if gap != 0.0 and gradient2 / gap > 0.0:
            rate = gradient2 / (gap * math.cos(element.angle))  # d eta / dx
        else:  # eta < 0: the generalized method (no relaxation, no gradient passed on)
            if element.angle <= 0.0:
                raise ShockExpansionNotApplicable(
                    "a cylinder element outside the second-order method (eta < 0)")
            rate, gradient2 = 0.0, 0.0
        flow = _ElementFlow(element.x, element.r, element.angle, x_end,
                            target if rate > 0.0 else load2, load2, rate)
        flows.append(flow)
        decay = math.exp(-rate * (x_end - element.x))
        p = cone_p - gap * decay if rate > 0.0 else p2
        m = _mach_from_pressure(total, p)
        gradient = gradient2 * decay
        load = flow.target + (flow.start - flow.target) * decay
        angle = element.angle
    return flows


# -- the body -------------------------------------------------------------------------------------
def shock_expansion_run(body: Body) -> int:
    """How many leading parts of ``body`` the method covers: the nose and the tubes behind it.

    Returns 0 when the first part is not a :class:`~aerorep.vehicle.geometry.Nose`, else
    1 + the number of :class:`~aerorep.vehicle.geometry.Tube` parts (or transitions of equal
    radii) directly behind it. A narrowing transition behind them is a boattail
    (:mod:`aerorep.aero.body_boattail`); anything else ends the run.
    """
    parts = body.parts
    if not isinstance(parts[0], Nose):
        return 0
    count = 1
    for part in parts[1:]:
        if isinstance(part, Tube) or (isinstance(part, Transition)
                                      and part.fore_radius == part.aft_radius):
            count += 1
        else:
            break
    return count


def nose_and_cylinder_normal_force_shock_expansion(body: Body, mach: float,
                                                   reference_area: float,
                                                   extra_cylinder: float = 0.0
                                                   ) -> tuple[np.ndarray, np.ndarray]:
    """Normal-force slope and its moment, per part, of a nose and cylinder: TN 3527's method.

    Parameters
    ----------
    body : Body
        Its leading run (:func:`shock_expansion_run`) is marched: a pointed nose (a vertical
        tip starts with its first chord, see the module notes) and the tubes behind it.
    mach : float
        Free-stream Mach number [-], > 1 with an attached tip shock and supersonic surface
        flow; [1]_ states the method for M / f_n = 0.4 to 2.
    reference_area : float
        S [m^2].
    extra_cylinder : float
        Length [m] of a cylinder of the run's radius marched beyond its end, whose share is
        returned as one more entry: the "cylinder in place of the boattail" that
        :func:`aerorep.aero.body_boattail.boattail_normal_force_increment_washington_pettis`
        adds its increment to.

    Returns
    -------
    slopes, moments : ndarray
        C_N_alpha [1/rad on S] of each part of the run (plus the extra cylinder), and its
        moment about the nose tip, C_N_alpha x_cp [m/rad]. At alpha -> 0; a cone alone gives
        Fig. 2's slope at 2/3 of its length.

    Raises
    ------
    ShockExpansionNotApplicable
        The body or the Mach number is outside the method (detached or subsonic tip flow,
        compression corners, a tangent cone past 30 deg, eta < 0 on a cylinder).
    """
    count = shock_expansion_run(body)
    if count == 0:
        raise ShockExpansionNotApplicable("the body does not start with a pointed nose")
    if not mach > 1.0:
        raise ShockExpansionNotApplicable("the method needs a supersonic free stream")
    parts = body.parts[:count]
    nose = parts[0]
    elements = _nose_elements(nose)
    end_of_run = parts[-1].x_aft
    end = end_of_run + max(extra_cylinder, 0.0)
    if end > nose.length and elements[-1].angle > 0.0:
        elements.append(_Element(nose.length, nose.aft_radius, 0.0))
    flows = _march(elements, end, float(mach))
    spans = [(p.x_fore, p.x_aft) for p in parts]
    if extra_cylinder > 0.0:
        spans.append((end_of_run, end))
    scale = 2.0 * math.pi / reference_area
    slopes, moments = [], []
    for a, b in spans:
        lift = moment = 0.0
        for flow in flows:
            dl, dm = flow.lift_and_moment(a, b)
            lift += dl
            moment += dm
        slopes.append(scale * lift)
        moments.append(scale * moment)
    return np.array(slopes), np.array(moments)


def shock_expansion_start_mach(body: Body) -> float:
    """Lowest Mach number [-] at which aerorep uses the method for ``body``: max(1.2, 0.4 f_n).

    1.2 is the upper end of the transonic regime (Anderson, Fundamentals of Aerodynamics,
    sec. 1.10.2, the value of :data:`aerorep.aero.fins.TRANSONIC_MACH`); 0.4 f_n the lower
    end of the method's stated validity in M / f_n ([1]_), f_n the nose's length over its
    base diameter.
    """
    nose = body.parts[0]
    fineness = nose.length / (2.0 * nose.aft_radius)
    return max(1.2, MIN_MACH_OVER_FINENESS * fineness)
