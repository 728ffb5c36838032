"""Planar rigid-body flight in the trajectory plane, rail to apogee.

Frames and state
----------------
The trajectory plane is the vertical plane of the launch azimuth: X
downrange, Z up (flat Earth, non-rotating). The body axis e_x points out of
the nose at pitch attitude theta above the horizon, e_x = (cos theta,
sin theta); the normal axis e_z = (sin theta, -cos theta) completes the
chapter's body frame (z "down" when the vehicle is horizontal, so that
positive alpha and positive pitch rate q are nose up). The state is

    y = (x, z, u, w, theta, q)

with x, z the position of the cg [m] (z above the launch site), u, w the
body-axis components of the inertial velocity [m/s], theta [rad] and
q = dtheta/dt [rad/s]. These are the pitch-plane equations of the chapter's
(14.1) written in body axes (the rotating frame gives the -q w and +q u terms):

    du/dt = F_x/m - q w,       dw/dt = F_z/m + q u,
    dx/dt = u cos(theta) + w sin(theta),   dz/dt = u sin(theta) - w cos(theta),
    dtheta/dt = q,
    I_yy dq/dt = M_N + M_T + M_damp - (dI_yy/dt + m_dot (x_e - x_cg)^2) q.

The last term is the chapter's (14.3-5a): the I_yy rate and the jet damping
m_dot x_e^2, with x_e measured from the current cg, as in c1 of (14.3-9).

Forces and moments
------------------
* Air-relative velocity: the wind W_x (component in the trajectory plane,
  :func:`aerorep.flight.model.wind_downrange`; the cross-wind is not
  modelled) gives u_a = u - W_x cos(theta), w_a = w - W_x sin(theta),
  V = |(u_a, w_a)|, alpha = atan2(w_a, u_a), M = V/a (14.1-1a),
  q_bar = rho V^2/2 (14.1-1c), Re/m = rho V/mu (14.1-1b).
* Normal force N = C_N(M, alpha) q_bar S along -e_z, acting at x_cp(M, alpha)
  from the coefficient table; its moment about the *current* cg is
  M_N = N (x_cg - x_cp) (14.1-2), (14.1-3), (14.1-7).
* Axial force A = C_A q_bar S along -e_x with C_A = cd0(M, Re/m, power_on),
  the zero-lift coefficient (C_T of (14.1-6b) at alpha -> 0; its growth with
  alpha is not modelled); power on while the thrust is > 0.
* Thrust T(t) from the motor curve, along the axis tilted by the
  misalignment delta in the pitch plane (T cos delta along e_x, T sin delta
  along e_z), applied at the nozzle exit x_e: M_T = T sin(delta) (x_e - x_cg)
  (14.3-4); positive delta pitches the nose up.
* Pitch damping M_damp = (C_m_q + C_m_alpha_dot) q_bar S d (q d / 2V) about
  the current cg ((14.1-9b) with alpha_dot = q, the chapter's short-period
  assumption), recomputed for each cg from the fin and body terms
  (:class:`aerorep.flight.model.AeroModel`). The normal force due to q
  (C_N_q) is left out.
* Gravity g(h) = g0 (r0/(r0 + h))^2 (US 1976 eq. 17) at the geometric
  altitude h above mean sea level.

Phases
------
1. Rail: theta fixed at the launch elevation, w = q = 0, motion along the rail
   only (the rail carries the normal force and the moments). The vehicle
   cannot slide back: while it sits still and the thrust is below the weight
   component along the rail, nothing moves. The phase ends when the distance
   travelled equals the rail length (rail exit, the last contact leaves), or,
   with the motor burnt out, when the vehicle stops on the rail (the flight
   then ends with ``status == "never_left_rail"``).
2. Powered free flight, rail exit to burnout (the last thrust-curve point).
3. Coast to apogee (vertical speed falls through zero).

Each phase is a :func:`scipy.integrate.solve_ivp` call (DOP853, see :data:`RTOL`) with
event functions (:mod:`aerorep.flight.events`); a pitch-rate impulse splits
the phase it falls in.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp

from aerorep.aero.buildup import CoefficientTable
from aerorep.constants import EARTH_RADIUS, G0
from aerorep.errors import InputError
from aerorep.flight import events as ev
from aerorep.flight.model import (
    AeroModel,
    DragGrid,
    MassTable,
    WindTable,
    atmosphere_table,
    drag_from_override,
    gravity_inverse_square,
)
from aerorep.vehicle.mass import mass_properties
from aerorep.vehicle.model import Vehicle

__all__ = ["FlightResult", "PreparedFlight", "fly", "fly_prepared", "prepare_flight"]

#: Integration method and tolerances (absolute per state component: x, z [m], u, w [m/s],
#: theta [rad], q [rad/s]). Chosen for speed at engineering accuracy: on the Mach 4
#: example (66 km apogee) they put the apogee within 2 m (3e-5) of a run at rtol 1e-11,
#: and its downrange distance within 1 m. In the coast, where the pitch mode is barely
#: excited and the steps are long, q is within about 5e-4 rad/s of a run at rtol 1e-10
#: (alpha within 2e-5 rad): the error estimate does not see the weak mode, and tightening
#: ATOL tenfold does not change it; a phase restarting (a pitch kick) moves q by as much.
#: tests/unit/test_flight.py checks the convergence of apogee and top Mach number.
METHOD = "DOP853"
RTOL = 1e-6
ATOL = (1e-2, 1e-2, 1e-3, 1e-3, 1e-6, 1e-5)
#: Default end of the integration if apogee is not reached [s].
DEFAULT_MAX_TIME = 3600.0
#: Default output spacing [s]: rail and powered flight, coast.
OUTPUT_STEP_POWERED = 0.01
OUTPUT_STEP_COAST = 0.1


# ------------------------------------------------------------------------------ preparation
@dataclass(frozen=True, slots=True, eq=False)
class PreparedFlight:
    """The lookup tables of one vehicle, coefficient table and drag law.

    Build it once with :func:`prepare_flight` to fly the same vehicle many
    times (dispersion, with and without wind, perturbations) at the cost of
    the integration alone.
    """

    vehicle: Vehicle
    aero: AeroModel
    drag: DragGrid
    cd0: object
    mass: MassTable


def prepare_flight(vehicle: Vehicle, coefficients: CoefficientTable | AeroModel,
                   cd0=None) -> PreparedFlight:
    """Prepare the tables that :func:`fly_prepared` looks up.

    Parameters
    ----------
    vehicle : Vehicle
    coefficients : CoefficientTable or AeroModel
        From :func:`aerorep.aero.buildup.build_coefficients` over Mach 0 to
        the flight's maximum and alpha 0 to 20 deg or more (beyond its ends
        the end values are held and the result is flagged).
    cd0 : callable, optional
        ``cd0(mach, reynolds_per_metre, power_on) -> ndarray``, the zero-lift
        axial coefficient on the reference area. Default: the vehicle file's
        ``drag:`` override (:func:`aerorep.flight.model.drag_from_override`).
    """
    if cd0 is None:
        cd0 = drag_from_override(vehicle.drag)
    if not callable(cd0):
        raise InputError(f"cd0 must be callable, got {type(cd0).__name__}", key="cd0",
                         expected="cd0(mach, reynolds_per_metre, power_on) -> ndarray")
    aero = coefficients if isinstance(coefficients, AeroModel) else AeroModel.from_table(
        vehicle, coefficients)
    return PreparedFlight(vehicle=vehicle, aero=aero, drag=DragGrid.sample(cd0, aero.mach_max),
                          cd0=cd0, mass=MassTable.from_vehicle(vehicle))


# ------------------------------------------------------------------------------ result
#: Units of the trajectory frame's columns.
UNITS = {
    "time": "s", "x": "m downrange", "altitude": "m above the site", "u": "m/s", "w": "m/s",
    "theta": "rad", "theta_deg": "deg", "q": "rad/s", "alpha": "rad", "alpha_deg": "deg",
    "flight_path_angle": "rad", "flight_path_angle_deg": "deg", "vx": "m/s", "vz": "m/s",
    "speed": "m/s (inertial)", "airspeed": "m/s", "wind_x": "m/s (downrange component)",
    "mach": "-", "dynamic_pressure": "Pa", "q_alpha": "Pa rad", "thrust": "N", "mass": "kg",
    "cg": "m from nose tip", "pitch_inertia": "kg m^2", "mass_flow": "kg/s",
    "pitch_inertia_rate": "kg m^2/s", "roll_inertia": "kg m^2", "cn": "-", "cd": "- (zero-lift axial, on S)",
    "x_cp": "m from nose tip", "x_np": "m from nose tip", "static_margin": "calibres",
    "cm_damping": "1/rad (about the current cg)", "reynolds_per_m": "1/m",
    "reynolds": "- (on body length)", "normal_force": "N", "axial_force": "N",
    "gravity": "m/s^2", "density": "kg/m^3", "speed_of_sound": "m/s", "phase": "-",
}


@dataclass(frozen=True, slots=True, eq=False)
class FlightResult:
    """One flight: the trajectory samples, its events and how it ended.

    Attributes
    ----------
    frame : pandas.DataFrame
        One row per output sample (and per event), columns in :data:`UNITS`.
    events : dict
        ``name -> dict`` with ``time_s``, ``altitude_m`` (above the site),
        ``x_m``, ``speed_m_s``, ``airspeed_m_s``, ``mach``,
        ``dynamic_pressure_pa``, ``alpha_deg``, ``theta_deg``,
        ``static_margin_cal``, ``mass_kg``, ``cg_m``; names ``rail_exit``,
        ``burnout``, ``max_q``, ``max_mach``, ``apogee`` (those reached) and
        ``pitch_kick`` when one was applied.
    status : str
        ``"apogee"``, ``"never_left_rail"``, ``"ground"`` (came down before
        apogee), ``"tumbled"`` (the angle of attack passed 90 deg in flight,
        :func:`aerorep.flight.events.tumble_event`; event ``tumble``) or ``"max_time"``.
    warnings : tuple of str
        Tables left (Mach or alpha beyond the coefficient table, altitude
        beyond the atmosphere table) and similar.
    wind : bool
        Whether the vehicle file's wind was flown.
    pitch_kick : tuple or None
        (time [s], delta q [rad/s]) as applied.
    """

    frame: pd.DataFrame
    events: dict
    status: str
    warnings: tuple = ()
    wind: bool = True
    pitch_kick: tuple | None = None
    units: dict = field(default_factory=lambda: dict(UNITS))

    @property
    def left_rail(self) -> bool:
        """True when the vehicle left the rail."""
        return "rail_exit" in self.events

    def summary(self) -> dict:
        """Flat figures of the flight (SI, the unit in the key), NaN where not reached."""
        f = self.frame
        ev_ = self.events
        nan = float("nan")

        def at(name, key):
            return float(ev_[name][key]) if name in ev_ else nan

        out = {
            "status": self.status,
            "left_rail": self.left_rail,
            "apogee_m": float(ev_["apogee"]["altitude_m"]) if "apogee" in ev_
            else float(f["altitude"].max()),
            "time_to_apogee_s": at("apogee", "time_s"),
            "apogee_downrange_m": at("apogee", "x_m"),
            "max_mach": at("max_mach", "mach") if "max_mach" in ev_ else float(f["mach"].max()),
            "max_speed_m_s": float(f["speed"].max()),
            "max_dynamic_pressure_pa": at("max_q", "dynamic_pressure_pa")
            if "max_q" in ev_ else float(f["dynamic_pressure"].max()),
            "time_of_max_q_s": at("max_q", "time_s"),
            "rail_exit_speed_m_s": at("rail_exit", "speed_m_s"),
            "rail_exit_time_s": at("rail_exit", "time_s"),
            "burnout_time_s": at("burnout", "time_s"),
            "burnout_altitude_m": at("burnout", "altitude_m"),
            "burnout_speed_m_s": at("burnout", "speed_m_s"),
            "max_alpha_deg": float(np.degrees(np.abs(f["alpha"]).max())),
            "max_q_alpha_pa_rad": float(np.abs(f["q_alpha"]).max()),
            "static_margin_rail_exit_cal": at("rail_exit", "static_margin_cal"),
            "static_margin_burnout_cal": at("burnout", "static_margin_cal"),
            "wind": self.wind,
        }
        free = f[f["phase"] != "rail"]
        if len(free):
            out["static_margin_min_cal"] = float(free["static_margin"].min())
            out["static_margin_max_cal"] = float(free["static_margin"].max())
        else:
            out["static_margin_min_cal"] = nan
            out["static_margin_max_cal"] = nan
        return out

    def to_csv(self, path=None, **kwargs):
        """Write (or return, if ``path`` is None) the trajectory as CSV, no index."""
        kwargs.setdefault("index", False)
        kwargs.setdefault("float_format", "%.9g")
        return self.frame.to_csv(path, **kwargs)


# ------------------------------------------------------------------------------ dynamics
def _rhs_factory(pf: PreparedFlight, wind: WindTable, rail: bool):
    """The right-hand side f(t, y) of one phase (see the module notes)."""
    vehicle = pf.vehicle
    atm = atmosphere_table()
    aero, drag, mass = pf.aero, pf.drag, pf.mass
    site = vehicle.launch.site_altitude
    s_ref = aero.reference_area
    d = aero.reference_length
    x_e = vehicle.propulsion.nozzle_exit
    delta = vehicle.propulsion.thrust_misalignment
    cos_d, sin_d = math.cos(delta), math.sin(delta)
    r0 = EARTH_RADIUS
    sqrt, cos, sin, atan2 = math.sqrt, math.cos, math.sin, math.atan2
    theta0 = vehicle.launch.elevation
    c0, s0 = cos(theta0), sin(theta0)

    if rail:
        def rhs(t, y):
            u = y[2]
            m = mass.at(t)[0]
            thrust = mass.thrust_at(t)
            h = y[1] + site
            rho, a, mu = atm.at(h)
            rr = r0 / (r0 + h)
            g = G0 * rr * rr
            ua = u - wind.at(y[1]) * c0
            v = ua if ua >= 0.0 else -ua
            cd = drag.at(v / a, rho * v / mu, thrust > 0.0)
            axial = cd * 0.5 * rho * ua * v * s_ref
            du = (thrust * cos_d - axial) / m - g * s0
            if u <= 0.0 and du < 0.0:
                du = 0.0  # resting on the launcher: no sliding back
            return [u * c0, u * s0, du, 0.0, 0.0, 0.0]

        return rhs

    # the free-flight RHS runs ~2000 times per flight: the lookups of the model classes
    # (AtmosphereTable.at, MassTable.at/thrust_at, AeroModel.normal/damping, DragGrid.at)
    # are inlined on local names (tests/unit/test_flight_model.py checks them against
    # the classes)
    bisect_right = bisect.bisect_right
    log10 = math.log10
    m_time, m_mass, m_cg = mass.time, mass.mass, mass.cg
    m_inertia, m_flow, m_irate = mass.inertia, mass.mass_flow, mass.inertia_rate
    m_end = m_time[-1]
    m_start = m_time[0]
    dry_m, dry_cg, dry_i = mass.arrays["dry"]
    th_time, th_thrust = mass.thrust_time, mass.thrust
    th_last = len(th_time) - 1
    a_bottom, a_step = atm.bottom, atm.step
    a_rho, a_a, a_mu = atm.density, atm.speed_of_sound, atm.viscosity
    a_n = len(a_rho) - 1
    w_const = wind.speed[0] if (len(wind.altitude) == 2 and wind.speed[0] == wind.speed[1]) \
        else None
    wind_at = wind.at
    ae_m0, ae_dm, ae_nm = aero.mach0, aero.mach_step, aero.n_mach
    ae_da, ae_na = aero.alpha_step, aero.n_alpha
    ae_cn, ae_cnx, ae_k0, ae_k1, ae_k2 = aero.cn, aero.cnx, aero.k0, aero.k1, aero.k2
    dr_dm, dr_nm = drag.mach_step, drag.n_mach
    dr_re0, dr_dre, dr_nre = drag.log_re_min, drag.log_re_step, drag.n_re
    dr_off, dr_on = drag.values
    damp_factor = 0.25 * s_ref * d * d

    def rhs(t, y):
        z, u, w, th, q = y[1], y[2], y[3], y[4], y[5]
        # mass properties and thrust (MassTable.at, MassTable.thrust_at)
        if t >= m_end:
            m, x_cg, inertia, m_dot, inertia_rate = dry_m, dry_cg, dry_i, 0.0, 0.0
        elif t <= m_start:  # before ignition (a staged flight's coast): nothing burns
            m, x_cg, inertia, m_dot, inertia_rate = m_mass[0], m_cg[0], m_inertia[0], 0.0, 0.0
        else:
            k = bisect_right(m_time, t) - 1
            k = max(k, 0)
            fr = (t - m_time[k]) / (m_time[k + 1] - m_time[k])
            m = m_mass[k] + fr * (m_mass[k + 1] - m_mass[k])
            x_cg = m_cg[k] + fr * (m_cg[k + 1] - m_cg[k])
            inertia = m_inertia[k] + fr * (m_inertia[k + 1] - m_inertia[k])
            m_dot = m_flow[k] + fr * (m_flow[k + 1] - m_flow[k])
            inertia_rate = m_irate[k] + fr * (m_irate[k + 1] - m_irate[k])
        if t < th_time[0] or t > th_time[th_last]:
            thrust = 0.0
        else:
            k = bisect_right(th_time, t) - 1
            if k >= th_last:
                thrust = th_thrust[th_last]
            else:
                thrust = th_thrust[k] + (t - th_time[k]) / (th_time[k + 1] - th_time[k]) * (
                    th_thrust[k + 1] - th_thrust[k])
        # atmosphere (AtmosphereTable.at) and gravity
        h = z + site
        sa = (h - a_bottom) / a_step
        if sa <= 0.0:
            rho, a, mu = a_rho[0], a_a[0], a_mu[0]
        elif sa >= a_n:
            rho, a, mu = a_rho[a_n], a_a[a_n], a_mu[a_n]
        else:
            k = int(sa)
            fr = sa - k
            rho = a_rho[k] + fr * (a_rho[k + 1] - a_rho[k])
            a = a_a[k] + fr * (a_a[k + 1] - a_a[k])
            mu = a_mu[k] + fr * (a_mu[k + 1] - a_mu[k])
        rr = r0 / (r0 + h)
        g = G0 * rr * rr
        # air-relative velocity
        c, s = cos(th), sin(th)
        wx = w_const if w_const is not None else wind_at(z)
        ua = u - wx * c
        wa = w - wx * s
        v = sqrt(ua * ua + wa * wa)
        alpha = atan2(wa, ua) if v > 0.0 else 0.0
        mach = v / a
        qs = 0.5 * rho * v * v * s_ref
        # normal force and damping (AeroModel.normal, AeroModel.damping)
        sm = (mach - ae_m0) / ae_dm
        if sm <= 0.0:
            i, f = 0, 0.0
        elif sm >= ae_nm - 1:
            i, f = ae_nm - 2, 1.0
        else:
            i = int(sm)
            f = sm - i
        aa = -alpha if alpha < 0.0 else alpha
        sg = aa / ae_da
        if sg >= ae_na - 1:
            j, gg = ae_na - 2, 1.0
        else:
            j = int(sg)
            gg = sg - j
        r_0, r_1 = ae_cn[i], ae_cn[i + 1]
        cn = (1 - f) * (r_0[j] + gg * (r_0[j + 1] - r_0[j])) + f * (
            r_1[j] + gg * (r_1[j + 1] - r_1[j]))
        r_0, r_1 = ae_cnx[i], ae_cnx[i + 1]
        cnx = (1 - f) * (r_0[j] + gg * (r_0[j + 1] - r_0[j])) + f * (
            r_1[j] + gg * (r_1[j + 1] - r_1[j]))
        if alpha < 0.0:
            cn, cnx = -cn, -cnx
        k0 = ae_k0[i] + f * (ae_k0[i + 1] - ae_k0[i])
        k1 = ae_k1[i] + f * (ae_k1[i + 1] - ae_k1[i])
        k2 = ae_k2[i] + f * (ae_k2[i + 1] - ae_k2[i])
        cm_damping = k0 - 2.0 * k1 * x_cg + k2 * x_cg * x_cg
        # zero-lift axial coefficient (DragGrid.at)
        sd = mach / dr_dm
        if sd >= dr_nm - 1:
            i, f = dr_nm - 2, 1.0
        else:
            i = int(sd)
            f = sd - i
        re_m = rho * v / mu
        sr = ((log10(re_m) if re_m > 0.0 else -1.0) - dr_re0) / dr_dre
        if sr <= 0.0:
            j, gg = 0, 0.0
        elif sr >= dr_nre - 1:
            j, gg = dr_nre - 2, 1.0
        else:
            j = int(sr)
            gg = sr - j
        tab = dr_on if thrust > 0.0 else dr_off
        r_0, r_1 = tab[i], tab[i + 1]
        cd = (1 - f) * ((1 - gg) * r_0[j] + gg * r_0[j + 1]) + f * (
            (1 - gg) * r_1[j] + gg * r_1[j + 1])
        # forces (body axes) and pitching moment about the current cg
        normal = cn * qs
        axial = cd * qs if ua >= 0.0 else -cd * qs
        mg = m * g
        fx = thrust * cos_d - axial - mg * s
        fz = thrust * sin_d - normal + mg * c
        arm_e = x_e - x_cg
        moment = (qs * (cn * x_cg - cnx)                       # N (x_cg - x_cp)
                  + thrust * sin_d * arm_e                     # (14.3-4)
                  + cm_damping * damp_factor * rho * v * q     # (14.1-9b), alpha_dot = q
                  - (inertia_rate + m_dot * arm_e * arm_e) * q)    # (14.3-5a)
        return [u * c + w * s, u * s - w * c, fx / m - q * w, fz / m + q * u, q,
                moment / inertia]

    return rhs


#: First step of a phase [s]: the phases start at discontinuities (rail exit, burnout,
#: a pitch kick), where scipy's own first-step guess is rejected many times over.
FIRST_STEP = 1e-3


def _solve(rhs, t0, t1, y0, events):
    sol = solve_ivp(rhs, (t0, t1), y0, method=METHOD, rtol=RTOL, atol=ATOL,
                    dense_output=True, events=events or None,
                    first_step=min(FIRST_STEP, t1 - t0))
    if sol.status < 0:  # pragma: no cover - a solver failure is a bug
        raise RuntimeError(f"flight integration failed at t = {sol.t[-1]:.6g} s: {sol.message}")
    return sol


# ------------------------------------------------------------------------------ flying
def fly(vehicle: Vehicle, coefficients: CoefficientTable | AeroModel, cd0=None, *,
        wind: bool = True, pitch_kick: tuple[float, float] | None = None,
        max_time: float | None = None, output_step: float | None = None) -> FlightResult:
    """Fly ``vehicle`` from the launch rail to apogee in the trajectory plane.

    Parameters
    ----------
    vehicle : Vehicle
        Geometry, mass, motor, launch rail (length, elevation, azimuth, site
        altitude) and wind (vehicle file).
    coefficients : CoefficientTable or AeroModel
        Normal force, cp and damping over Mach 0 to the flight's maximum and
        alpha 0 to 20 deg or more (moments about any x_ref: they are moved to
        the current cg).
    cd0 : callable, optional
        ``cd0(mach, reynolds_per_metre, power_on) -> ndarray``, zero-lift axial
        coefficient [-] on the reference area; default the vehicle's ``drag:``
        override.
    wind : bool
        Fly the vehicle file's wind (its component in the trajectory plane);
        False flies in still air.
    pitch_kick : (float, float), optional
        (time [s], delta q [rad/s]): a pitch-rate impulse added to q at that
        time (applied at rail exit if it falls on the rail).
    max_time : float, optional
        End of the integration if apogee is not reached [s]; default 3600 s.
    output_step : float, optional
        Spacing of the output samples [s]; default 0.01 s on the rail and
        under thrust, 0.1 s in the coast.

    Returns
    -------
    FlightResult

    Notes
    -----
    Equations, forces and phases: see the module notes. Valid for a
    single-stage rigid vehicle in the pitch plane (no roll coupling, no
    cross-wind), flat non-rotating Earth, alpha within the coefficient table.
    """
    return fly_prepared(prepare_flight(vehicle, coefficients, cd0), wind=wind,
                        pitch_kick=pitch_kick, max_time=max_time, output_step=output_step)


def fly_prepared(pf: PreparedFlight, *, wind: bool = True,
                 pitch_kick: tuple[float, float] | None = None, max_time: float | None = None,
                 output_step: float | None = None, initial_state=None,
                 start_time: float = 0.0, ignition_time: float = 0.0) -> FlightResult:
    """:func:`fly` with the tables of :func:`prepare_flight` (same parameters).

    The three keywords below let a staged flight (:mod:`aerorep.flight.staged`) fly
    one configuration from where the one before it separated; their defaults give
    the ordinary flight from the rail.

    Parameters
    ----------
    initial_state : array_like of 6 floats, optional
        Start in free flight (no rail) from y = (x, z, u, w, theta, q) at
        ``start_time`` instead of on the rail at rest at t = 0.
    start_time : float
        Time of ``initial_state`` [s, flight time]; only with ``initial_state``.
    ignition_time : float
        Flight time of this vehicle's motor ignition [s]: the motor's curve and the
        mass properties run on t - ignition_time (before it, the loaded vehicle with
        no thrust). ``max_time``, the pitch kick's time and every time in the result
        are flight times.
    """
    vehicle = pf.vehicle
    t_max = DEFAULT_MAX_TIME if max_time is None else float(max_time)
    offset = float(ignition_time)
    t_start = float(start_time)
    if not (math.isfinite(offset) and math.isfinite(t_start)):
        raise InputError("start_time and ignition_time must be finite", key="ignition_time")
    if initial_state is None:
        if t_start != 0.0 or offset != 0.0:
            raise InputError("a flight from the rail starts at t = 0 with ignition: give "
                             "start_time and ignition_time only with initial_state",
                             key="initial_state")
    else:
        initial_state = np.array(initial_state, dtype=float).reshape(-1)
        if initial_state.shape != (6,) or not np.all(np.isfinite(initial_state)):
            raise InputError("initial_state must be 6 finite numbers (x, z, u, w, theta, q)",
                             key="initial_state")
    if not (math.isfinite(t_max) and t_max > t_start):
        raise InputError(f"max_time must be after the start ({t_start:g} s), got "
                         f"{max_time!r}" if t_start else
                         f"max_time must be positive, got {max_time!r}", key="max_time")
    kick = None
    if pitch_kick is not None:
        try:
            kick = (float(pitch_kick[0]), float(pitch_kick[1]))
        except (TypeError, ValueError, IndexError):
            raise InputError(f"pitch_kick must be (time_s, delta_q_rad_s), got {pitch_kick!r}",
                             key="pitch_kick") from None
        if not all(math.isfinite(v) for v in kick) or kick[0] < t_start:
            raise InputError(f"pitch_kick must be finite with time >= {t_start:g} s (the "
                             f"start), got {pitch_kick!r}", key="pitch_kick")
    if offset != 0.0:  # integrate on the motor's time; shifted back to flight time below
        result = fly_prepared(pf, wind=wind, max_time=t_max - offset, output_step=output_step,
                              pitch_kick=None if kick is None else (kick[0] - offset, kick[1]),
                              initial_state=initial_state, start_time=t_start - offset)
        return _shifted(result, offset)
    wind_table = WindTable.from_vehicle(vehicle, enabled=wind)
    t_b = pf.mass.burn_time
    launch = vehicle.launch
    theta0 = launch.elevation
    segments = []  # (phase name, solution)
    found: dict = {}

    # --- 1. rail ----------------------------------------------------------------------------
    y = np.array([0.0, 0.0, 0.0, 0.0, theta0, 0.0])
    rail_rhs = _rhs_factory(pf, wind_table, rail=True)
    exit_ev = ev.rail_exit_event(launch.rail_length, theta0)
    t = 0.0
    left = False
    rail_phases = ((min(t_b, t_max), [exit_ev]), (t_max, [exit_ev, ev.rail_stop_event()]))
    if initial_state is not None:  # already flying: no rail
        y, t, left, rail_phases = initial_state.copy(), t_start, True, ()
    t_first = t
    for t_end, evs in rail_phases:
        if t_end <= t:
            continue
        sol = _solve(rail_rhs, t, t_end, y, evs)
        segments.append(("rail", sol))
        t, y = float(sol.t[-1]), sol.y[:, -1].copy()
        if sol.t_events[0].size:
            left = True
            break
        if len(evs) > 1 and sol.t_events[1].size:
            break
        if t >= t_max:
            break
        if y[2] <= ev.RAIL_STOP_SPEED and t >= t_b:
            break
    status = "never_left_rail"
    if left:
        if initial_state is None:
            found["rail_exit"] = t
        status = "max_time"
        # --- 2. powered flight, 3. coast ------------------------------------------------
        free_rhs = _rhs_factory(pf, wind_table, rail=False)
        stops = [ev.apogee_event(), ev.ground_event(), ev.tumble_event(wind_table.at)]
        bounds = sorted({b for b in (0.0, t_b, t_max) if t < b < t_max} | {t_max})
        if kick is not None and kick[0] < t_max:
            kick = (max(kick[0], t), kick[1])
            bounds = sorted(set(bounds) | {kick[0]})
        for t_end in bounds:
            if t_end > t:
                sol = _solve(free_rhs, t, t_end, y, stops)
                segments.append(("powered" if 0.0 <= t < t_b else "coast", sol))
                t, y = float(sol.t[-1]), sol.y[:, -1].copy()
                if sol.t_events[0].size:
                    found["apogee"] = t
                    status = "apogee"
                    break
                if sol.t_events[1].size:
                    status = "ground"
                    break
                if sol.t_events[2].size:
                    found["tumble"] = t
                    status = "tumbled"
                    break
            if kick is not None and t == kick[0] and "pitch_kick" not in found:
                y[5] += kick[1]
                found["pitch_kick"] = t
            if t >= t_max:
                break
    if t_first <= t_b <= t:
        found["burnout"] = t_b

    frame, warnings = _sample(pf, wind_table, segments, found, output_step)
    event_rows = _events(pf, wind_table, segments, frame, found)
    return FlightResult(frame=frame, events=event_rows, status=status,
                        warnings=tuple(warnings), wind=wind,
                        pitch_kick=None if "pitch_kick" not in found else (found["pitch_kick"],
                                                                            kick[1]))


def _shifted(result: FlightResult, offset: float) -> FlightResult:
    """``result`` with every time moved by ``offset`` [s] (motor time to flight time)."""
    frame = result.frame.copy()
    frame["time"] = frame["time"] + offset
    events = {name: {**row, "time_s": row["time_s"] + offset}
              for name, row in result.events.items()}
    kick = None if result.pitch_kick is None else (result.pitch_kick[0] + offset,
                                                   result.pitch_kick[1])
    return FlightResult(frame=frame, events=events, status=result.status,
                        warnings=result.warnings, wind=result.wind, pitch_kick=kick)


# ------------------------------------------------------------------------------ output
def _state_at(segments, times):
    """States at ``times`` from the phases' dense output (a time on a boundary takes the
    later phase, i.e. after a pitch kick)."""
    times = np.asarray(times, dtype=float)
    out = np.empty((6, times.size))
    phase = np.empty(times.size, dtype=object)
    for k, (name, sol) in enumerate(segments):
        lo, hi = sol.t[0], sol.t[-1]
        last = k == len(segments) - 1
        sel = (times >= lo) & ((times < hi) | (last & (times <= hi)))
        if sel.any():
            out[:, sel] = sol.sol(times[sel])
            phase[sel] = name
            if name == "rail":
                out[3, sel] = 0.0
                out[4, sel] = segments[0][1].y[4, 0]
                out[5, sel] = 0.0
    return out, phase


def _derived(pf: PreparedFlight, wind: WindTable, times, states, phase) -> pd.DataFrame:
    """The trajectory frame's columns at ``times`` with ``states`` (vectorised)."""
    vehicle = pf.vehicle
    aero = pf.aero
    t = np.asarray(times, dtype=float)
    x, z, u, w, th, q = states
    h = z + vehicle.launch.site_altitude
    rho, a, mu = atmosphere_table().at_array(h)
    g = gravity_inverse_square(h)
    c, s = np.cos(th), np.sin(th)
    wx = wind.at_array(z)
    ua = u - wx * c
    wa = w - wx * s
    v = np.hypot(ua, wa)
    on_rail = phase == "rail"
    alpha = np.where(on_rail | (v == 0.0), 0.0, np.arctan2(wa, ua))
    mach = v / a
    qbar = 0.5 * rho * v * v
    props = mass_properties(vehicle, t)
    thrust = np.asarray(vehicle.motor.thrust_at(t), dtype=float)
    re_m = rho * v / mu
    cd = np.empty_like(t)
    powered = thrust > 0.0
    for power in (False, True):
        sel = powered == power
        if sel.any():
            cd[sel] = np.asarray(pf.cd0(mach[sel], re_m[sel], power), dtype=float)
    cn, cnx = aero.normal_array(mach, alpha)
    cn = np.where(on_rail, 0.0, cn)
    x_np = aero.x_np_array(mach)
    small = np.abs(cn) < 1e-9
    x_cp = np.where(small, x_np, cnx / np.where(small, 1.0, cn))
    vx = u * c + w * s
    vz = u * s - w * c
    d = aero.reference_length
    frame = pd.DataFrame({
        "time": t, "x": x, "altitude": z, "u": u, "w": w, "theta": th,
        "theta_deg": np.degrees(th), "q": q, "alpha": alpha, "alpha_deg": np.degrees(alpha),
        "flight_path_angle": np.arctan2(vz, vx),
        "flight_path_angle_deg": np.degrees(np.arctan2(vz, vx)),
        "vx": vx, "vz": vz, "speed": np.hypot(vx, vz), "airspeed": v, "wind_x": wx,
        "mach": mach, "dynamic_pressure": qbar, "q_alpha": qbar * alpha, "thrust": thrust,
        "mass": props.mass, "cg": props.cg, "pitch_inertia": props.pitch_inertia,
        "mass_flow": props.mass_flow, "pitch_inertia_rate": props.pitch_inertia_rate,
        "roll_inertia": props.roll_inertia, "cn": cn, "cd": cd, "x_cp": x_cp, "x_np": x_np,
        "static_margin": (x_np - props.cg) / d,
        "cm_damping": aero.damping_array(mach, props.cg),
        "reynolds_per_m": re_m, "reynolds": re_m * vehicle.length,
        "normal_force": cn * qbar * aero.reference_area,
        "axial_force": cd * qbar * aero.reference_area,
        "gravity": g, "density": rho, "speed_of_sound": a, "phase": phase.astype(str),
    })
    return frame


def _sample(pf, wind, segments, found, output_step):
    times = []
    for name, sol in segments:
        lo, hi = float(sol.t[0]), float(sol.t[-1])
        step = output_step or (OUTPUT_STEP_COAST if name == "coast" else OUTPUT_STEP_POWERED)
        n = max(math.ceil((hi - lo) / step), 1)
        times.append(np.linspace(lo, hi, n + 1))
    grid = np.unique(np.concatenate(times + [np.array(list(found.values()), dtype=float)]))
    end = float(segments[-1][1].t[-1])
    grid = grid[grid <= end]
    states, phase = _state_at(segments, grid)
    # max Mach and max dynamic pressure: the largest sample in free flight, refined on
    # the dense output to 1/200 of the sample spacing; their times join the samples
    extra = _refine_maxima(pf, wind, segments, grid, states, phase)
    found.update(extra)
    new = np.setdiff1d(np.array(list(extra.values()), dtype=float), grid)
    if new.size:
        st, ph = _state_at(segments, new)
        grid = np.concatenate((grid, new))
        order = np.argsort(grid, kind="stable")
        grid = grid[order]
        states = np.concatenate((states, st), axis=1)[:, order]
        phase = np.concatenate((phase, ph))[order]
    frame = _derived(pf, wind, grid, states, phase)
    warnings = []
    free = frame[frame["phase"] != "rail"]
    # coefficients matter only where the air loads do: ignore the samples below 1 % of
    # the largest dynamic pressure (near apogee alpha is ill-defined and harmless)
    if len(free):
        free = free[free["dynamic_pressure"] >= 0.01 * free["dynamic_pressure"].max()]
    if len(free):
        if free["mach"].max() > pf.aero.mach_max + 1e-9:
            warnings.append(f"Mach {free['mach'].max():.4g} exceeds the coefficient table "
                            f"(to {pf.aero.mach_max:.3g}): its end values were used")
        for law in _drag_tables(pf.cd0):
            top = float(law.mach[-1])
            if free["mach"].max() > top + 1e-9:
                warnings.append(f"Mach {free['mach'].max():.4g} exceeds the vehicle file's "
                                f"drag table (to Mach {top:.3g}): its last C_D, "
                                f"{float(law.cd[-1]):.3g}, was held beyond it")
        if np.abs(free["alpha"]).max() > pf.aero.alpha_max + 1e-9:
            warnings.append(f"alpha {np.degrees(np.abs(free['alpha']).max()):.3g} deg exceeds "
                            f"the coefficient table (to {np.degrees(pf.aero.alpha_max):.3g} "
                            "deg): its end values were used")
    top = frame["altitude"].max() + pf.vehicle.launch.site_altitude
    if top > 150_000.0:
        warnings.append(f"altitude {top:.6g} m exceeds the atmosphere table (150 km)")
    return frame, warnings


def _drag_tables(cd0) -> list:
    """The Mach tables among a :class:`~aerorep.flight.model.DragFromOverride`'s laws
    (power off, then power on if it is another table), for the range warning."""
    laws = [getattr(cd0, "power_off", None), getattr(cd0, "power_on", None)]
    out = []
    for law in laws:
        if getattr(law, "kind", None) == "table" and all(law is not o for o in out):
            out.append(law)
    return out


def _event_row(row) -> dict:
    return {
        "time_s": float(row["time"]), "altitude_m": float(row["altitude"]),
        "x_m": float(row["x"]), "speed_m_s": float(row["speed"]),
        "airspeed_m_s": float(row["airspeed"]), "mach": float(row["mach"]),
        "dynamic_pressure_pa": float(row["dynamic_pressure"]),
        "alpha_deg": float(row["alpha_deg"]), "theta_deg": float(row["theta_deg"]),
        "static_margin_cal": float(row["static_margin"]), "mass_kg": float(row["mass"]),
        "cg_m": float(row["cg"]), "thrust_n": float(row["thrust"]),
    }


def _refine_maxima(pf, wind, segments, grid, states, phase) -> dict:
    """Times of the largest Mach number and dynamic pressure in free flight."""
    free = phase != "rail"
    if not free.any():
        return {}
    out = {}
    values = _mach_and_qbar(pf, wind, states)
    for name, value in (("max_mach", values[0]), ("max_q", values[1])):
        k = int(np.argmax(np.where(free, value, -np.inf)))
        lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, grid.size - 1)]
        t = np.unique(np.append(np.linspace(lo, hi, 201), grid[k]))
        st, ph = _state_at(segments, t)
        fine = _mach_and_qbar(pf, wind, st)[0 if name == "max_mach" else 1]
        out[name] = float(t[int(np.argmax(np.where(ph != "rail", fine, -np.inf)))])
    return out


def _mach_and_qbar(pf, wind, states):
    """Mach number and dynamic pressure [Pa] of free-flight ``states`` (vectorised)."""
    z, u, w, th = states[1], states[2], states[3], states[4]
    rho, a, _ = atmosphere_table().at_array(z + pf.vehicle.launch.site_altitude)
    wx = wind.at_array(z)
    v = np.hypot(u - wx * np.cos(th), w - wx * np.sin(th))
    return v / a, 0.5 * rho * v * v


def _events(pf, wind, segments, frame, found) -> dict:
    """The event rows: each event's time is one of the frame's samples."""
    times = frame["time"].to_numpy()
    out = {}
    for name in ("rail_exit", "burnout", "max_q", "max_mach", "pitch_kick", "apogee",
                 "tumble"):
        if name in found:
            i = int(np.argmin(np.abs(times - found[name])))
            out[name] = _event_row(frame.iloc[i])  # at a kick: the state after it
    return {k: out[k] for k in sorted(out, key=lambda n: out[n]["time_s"])}
