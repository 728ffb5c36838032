"""Flight simulation against closed forms, conservation laws and physical behaviour."""

import dataclasses
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy.optimize import brentq

from aerorep.aero.buildup import build_coefficients
from aerorep.constants import EARTH_RADIUS, G0
from aerorep.flight import (
    drag_from_override,
    fly,
    fly_prepared,
    prepare_flight,
    trajectory,
)
from aerorep.io.vehicle_yaml import load_vehicle
from aerorep.vehicle.model import DragOverride, Environment, Wind
from aerorep.vehicle.motor import Motor

ROOT = Path(__file__).resolve().parents[2]
MU = G0 * EARTH_RADIUS**2  # g0 r0^2 of the inverse-square gravity [m^3/s^2]


def _zero_cd(mach, reynolds_per_metre, power_on):
    return np.zeros_like(np.asarray(mach, dtype=float))


FIT = drag_from_override(DragOverride(kind="fit", a=0.3, c=0.4, a_prime=0.12, b_prime=0.58))


@pytest.fixture(scope="module")
def m4():
    vehicle = load_vehicle(ROOT / "vehicles" / "sounding_rocket_m4.yaml")
    table = build_coefficients(vehicle, np.linspace(0.0, 6.0, 31),
                               np.radians(np.arange(0.0, 21.0, 4.0)))
    return vehicle, table


def _no_lift(table):
    frame = table.frame.copy()
    frame["CN"] = 0.0
    frame["CN_alpha"] = 0.0  # the flight keeps the table's slope at alpha = 0 exactly
    return dataclasses.replace(table, frame=frame)


def _still(vehicle, *, elevation=None, misalignment=None):
    launch = vehicle.launch if elevation is None else dataclasses.replace(
        vehicle.launch, elevation=elevation)
    prop = vehicle.propulsion if misalignment is None else dataclasses.replace(
        vehicle.propulsion, thrust_misalignment=misalignment)
    return dataclasses.replace(vehicle, launch=launch, propulsion=prop,
                               environment=Environment(wind=Wind(speed=0.0)))


# --------------------------------------------------------------------------- vacuum
@pytest.fixture(scope="module")
def vacuum(m4):
    vehicle, table = m4
    return fly(vehicle, _no_lift(table), _zero_cd, wind=False)


def test_vacuum_coast_reaches_the_inverse_square_culmination(vacuum):
    """No drag, no lift: the vertical motion after burnout is 1-D in g(z) = mu/(r0+z)^2,
    so vz_b^2/2 = mu (1/r_b - 1/r_a) exactly (flat Earth, gravity along -Z)."""
    b = vacuum.events["burnout"]
    row = vacuum.frame.iloc[int(np.argmin(np.abs(vacuum.frame["time"] - b["time_s"])))]
    site = 0.0
    r_b = EARTH_RADIUS + site + row["altitude"]
    r_a = 1.0 / (1.0 / r_b - row["vz"] ** 2 / (2.0 * MU))
    # integration tolerance (rtol 1e-6 over a 120 s coast): 2e-5 of the culmination height
    assert vacuum.summary()["apogee_m"] == pytest.approx(r_a - EARTH_RADIUS - site, rel=2e-5)


def test_vacuum_apogee_against_constant_g_closed_form(vacuum):
    """v^2 sin^2(gamma) / (2 g0) above burnout, up to the gravity-variation effect: the
    inverse-square law raises the culmination by about (h_b + h_a)/r0 relative."""
    f = vacuum.frame
    b = vacuum.events["burnout"]
    row = f.iloc[int(np.argmin(np.abs(f["time"] - b["time_s"])))]
    v, gamma = row["speed"], row["flight_path_angle"]
    constant_g = row["altitude"] + v**2 * math.sin(gamma) ** 2 / (2.0 * G0)
    apogee = vacuum.summary()["apogee_m"]
    gravity_effect = (row["altitude"] + apogee) / EARTH_RADIUS
    assert apogee > constant_g
    assert apogee == pytest.approx(constant_g, rel=1.1 * gravity_effect)


def test_vacuum_energy_is_conserved_in_the_coast(vacuum):
    """Specific energy v^2/2 - mu/r is constant without drag or thrust. The integration's
    rtol 1e-6 allows ~1e-6 of the speed per step, and the coast takes ~50 steps: 3e-5 of
    the kinetic energy at burnout."""
    f = vacuum.frame[vacuum.frame["phase"] == "coast"]
    energy = 0.5 * f["speed"] ** 2 - MU / (EARTH_RADIUS + f["altitude"])
    scale = 0.5 * f["speed"].iloc[0] ** 2
    assert np.ptp(energy) / scale < 3e-5


def test_vertical_vacuum_burnout_speed_is_the_rocket_equation(m4):
    """Vertical, no drag, no misalignment: v_b = c ln(m0/m_b) - integral g dt, c = I/m_p
    (the motor model's constant exhaust velocity)."""
    vehicle, table = m4
    vertical = _still(vehicle, elevation=math.pi / 2, misalignment=0.0)
    res = fly(vertical, _no_lift(table), _zero_cd)
    f = res.frame[res.frame["time"] <= res.events["burnout"]["time_s"] + 1e-12]
    motor = vehicle.motor
    c = motor.total_impulse / motor.propellant_mass
    m0 = vehicle.liftoff_mass
    gravity_loss = np.trapezoid(f["gravity"], f["time"])  # 0.01 s samples: error < 1e-6
    expected = c * math.log(m0 / vehicle.dry.mass) - gravity_loss
    assert res.events["burnout"]["speed_m_s"] == pytest.approx(expected, rel=1e-5)


# --------------------------------------------------------------------------- rail
def test_rail_exit_speed_constant_thrust_closed_form(m4):
    """Constant thrust T, m = m0 - m_dot t, no drag on the rail of length L at elevation e:
    v = c ln(m0/m) - g t sin(e), s = (c/m_dot)(m0 - m - m ln(m0/m)) - g t^2 sin(e)/2."""
    vehicle, table = m4
    res = fly(_still(vehicle), table, _zero_cd)
    motor = vehicle.motor
    thrust = motor.max_thrust
    c = motor.effective_exhaust_velocity
    m_dot = thrust / c
    m0 = vehicle.liftoff_mass
    sin_e = math.sin(vehicle.launch.elevation)
    g = G0  # site at sea level; over 8 m g changes by 2.5e-6

    def mass(t):
        return m0 - m_dot * t

    def distance(t):
        m = mass(t)
        return (c / m_dot) * (m0 - m - m * math.log(m0 / m)) - 0.5 * g * sin_e * t * t

    t_exit = brentq(lambda t: distance(t) - vehicle.launch.rail_length, 1e-6, 5.0)
    v_exit = c * math.log(m0 / mass(t_exit)) - g * sin_e * t_exit
    ev = res.events["rail_exit"]
    assert ev["time_s"] == pytest.approx(t_exit, rel=1e-6)
    assert ev["speed_m_s"] == pytest.approx(v_exit, rel=1e-6)


def test_a_vehicle_too_heavy_to_lift_off_ends_on_the_rail(m4):
    vehicle, table = m4
    weak = Motor.constant_thrust(0.5 * vehicle.dry.mass * G0, 2.0,
                                 vehicle.motor.propellant_mass)  # below the weight all burn
    heavy = dataclasses.replace(vehicle, propulsion=dataclasses.replace(vehicle.propulsion,
                                                                        motor=weak))
    res = fly(heavy, table, FIT)
    assert res.status == "never_left_rail"
    assert not res.left_rail
    s = res.summary()
    assert math.isnan(s["rail_exit_speed_m_s"]) and s["apogee_m"] == pytest.approx(0.0, abs=1e-9)
    assert res.frame["u"].max() == 0.0


def test_a_vehicle_with_its_fins_on_the_nose_tumbles_and_the_flight_ends_there():
    """The model rocket with its fins moved onto the nose cone is unstable nose first and
    stable tail first: it turns round in flight. The flight ends at the first passage of the
    angle of attack through 90 deg (status "tumbled", event "tumble"), not flown on at
    alpha = 180 deg, where the held end values of the table flip sign every step (that
    flight ran for over ten minutes without getting past 3 s)."""
    from aerorep.flight import events as ev

    vehicle = load_vehicle(ROOT / "vehicles" / "model_rocket.yaml")
    fins = dataclasses.replace(vehicle.fins[0], leading_edge=0.010,
                               body_radius=vehicle.body.radius_at(0.035))
    forward = dataclasses.replace(vehicle, fins=(fins,))
    table = build_coefficients(forward, np.linspace(0.0, 0.5, 11),
                               np.radians(np.arange(0.0, 31.0, 5.0)))
    res = fly(forward, table, FIT)
    assert res.status == "tumbled"
    tumble = res.events["tumble"]
    assert tumble["time_s"] == pytest.approx(float(res.frame["time"].iloc[-1]))
    assert abs(tumble["alpha_deg"]) == pytest.approx(90.0, abs=1.0)
    assert tumble["airspeed_m_s"] > ev.TUMBLE_MIN_AIRSPEED
    assert "apogee" not in res.events
    # the stock model rocket flies to apogee with the same event armed
    assert fly(vehicle, build_coefficients(vehicle, np.linspace(0.0, 0.5, 11),
                                           np.radians(np.arange(0.0, 31.0, 5.0))),
               FIT).status == "apogee"


def test_tumble_event_fires_on_the_body_axis_air_speed_above_the_threshold():
    from aerorep.flight import events as ev

    event = ev.tumble_event(lambda z: 3.0)  # 3 m/s wind along +x
    theta = math.radians(90.0)  # body axis vertical: the wind is broadside
    # flying up at 20 m/s: u_a = 20 (the wind has no axial part)
    assert event(0.0, [0, 100, 20.0, 0.0, theta, 0]) == pytest.approx(20.0)
    # tail first at 20 m/s: negative
    assert event(0.0, [0, 100, -20.0, 0.0, theta, 0]) == pytest.approx(-20.0)
    # at a tail slide of 2 m/s (air speed sqrt(2^2 + 3^2) < 5 m/s): held positive
    assert event(0.0, [0, 100, -2.0, 0.0, theta, 0]) == 1.0
    # body axis horizontal into a 3 m/s head wind... u_a = u - W cos(theta)
    assert event(0.0, [0, 100, 10.0, 0.0, 0.0, 0]) == pytest.approx(7.0)
    assert event.terminal and event.direction == -1.0


def test_a_vehicle_that_moves_but_stops_on_the_rail(m4):
    """Thrust above the weight for a moment, too short to reach the rail's end."""
    vehicle, table = m4
    short = Motor.constant_thrust(1.5 * vehicle.liftoff_mass * G0, 0.2, 0.5)
    v = dataclasses.replace(vehicle, propulsion=dataclasses.replace(vehicle.propulsion,
                                                                    motor=short))
    res = fly(v, table, FIT)
    assert res.status == "never_left_rail"
    travelled = res.frame["x"] * math.cos(v.launch.elevation) + res.frame["altitude"] * math.sin(
        v.launch.elevation)
    assert 0.0 < travelled.max() < v.launch.rail_length


# --------------------------------------------------------------------------- attitude
VERTICAL_THETA_TOL = 1e-4
"""A vertical flight is seeded off vertical only by cos(pi/2) = 6e-17 in floating point;
below the integration's absolute tolerances (1e-6 rad, 1e-5 rad/s) the pitch motion is
not error-controlled, so the attitude wanders at that level: 1e-4 rad bounds it with a
margin of 4, and is 300 times less than the 8 m/s wind turns the same vehicle."""


def test_vertical_launch_in_still_air_stays_vertical(m4):
    vehicle, table = m4
    res = fly(_still(vehicle, elevation=math.pi / 2, misalignment=0.0), table, FIT)
    f = res.frame
    assert np.abs(f["theta"] - math.pi / 2).max() < VERTICAL_THETA_TOL
    assert np.abs(f["x"]).max() < VERTICAL_THETA_TOL * res.summary()["apogee_m"]


def test_weathercocking_turns_the_nose_into_the_wind(m4):
    """Wind from the launch azimuth (a head wind, W_x < 0): a statically stable vehicle
    pitches its nose towards +x, into the wind, and drifts upwind; without wind it stays
    vertical."""
    vehicle, table = m4
    vertical = _still(vehicle, elevation=math.pi / 2, misalignment=0.0)
    windy = dataclasses.replace(vertical, environment=Environment(
        wind=Wind(speed=8.0, direction=vertical.launch.azimuth)))
    res = fly(windy, table, FIT)
    calm = fly(windy, table, FIT, wind=False)
    assert res.frame["wind_x"].iloc[0] == pytest.approx(-8.0)
    free = res.frame[res.frame["phase"] != "rail"]
    assert free["theta"].iloc[5] < math.pi / 2  # nose tipped towards +x
    assert res.events["apogee"]["x_m"] > 100.0
    assert np.abs(calm.frame["theta"] - math.pi / 2).max() < VERTICAL_THETA_TOL
    assert math.pi / 2 - free["theta"].min() > 300 * VERTICAL_THETA_TOL


def test_pitch_kick_is_applied_and_damped(m4):
    """A pitch-rate impulse after burnout raises q by dq at once, and the statically and
    dynamically stable vehicle damps it out (|q| ten periods later far below dq)."""
    vehicle, table = m4
    pf = prepare_flight(_still(vehicle, misalignment=0.0), table, FIT)
    t_k = fly_prepared(pf, wind=False).events["burnout"]["time_s"] + 0.5
    dq = 0.05
    # the unkicked flight with a zero kick at t_k: both integrate the same phases, since a
    # phase restarts with a small step (an unsplit coast differs by up to 4e-4 rad/s in q)
    base = fly_prepared(pf, wind=False, pitch_kick=(t_k, 0.0), output_step=0.002)
    kicked = fly_prepared(pf, wind=False, pitch_kick=(t_k, dq), output_step=0.002)
    assert kicked.events["pitch_kick"]["time_s"] == pytest.approx(t_k)
    f = kicked.frame
    q0 = np.interp(t_k, base.frame["time"], base.frame["q"])
    after = f[f["time"] >= t_k]
    # the two flights' q differ by their integration error, ~1e-5 rad/s (atol on q)
    assert after["q"].iloc[0] - q0 == pytest.approx(dq, abs=1e-4)
    later = f[(f["time"] > t_k + 3.0) & (f["time"] < t_k + 3.5)]
    q_base = np.interp(later["time"], base.frame["time"], base.frame["q"])
    assert np.abs(later["q"] - q_base).max() < 0.05 * dq


def test_pitch_kick_oscillates_at_the_short_period_frequency(m4):
    """The non-linear response to a kick oscillates at the (14.3-10) frequency
    eta = sqrt(4 c2 I - c1^2)/(2 I) of the flight point (c2 = -C_m_alpha q_bar S d,
    c1 from (14.3-9)). The flight point drifts as the vehicle decelerates, so the
    first period is compared within 5 %."""
    vehicle, table = m4
    pf = prepare_flight(_still(vehicle, misalignment=0.0), table, FIT)
    base = fly_prepared(pf, wind=False)
    t_k = base.events["burnout"]["time_s"] + 0.5
    kicked = fly_prepared(pf, wind=False, pitch_kick=(t_k, 0.02), output_step=0.001)
    f = kicked.frame[(kicked.frame["time"] >= t_k) & (kicked.frame["time"] < t_k + 2.0)]
    dq = f["q"].to_numpy() - np.interp(f["time"], base.frame["time"], base.frame["q"])
    t = f["time"].to_numpy()
    crossings = t[1:][(dq[:-1] > 0) & (dq[1:] <= 0)]  # downward zero crossings
    period = crossings[1] - crossings[0]
    row = base.frame.iloc[int(np.argmin(np.abs(base.frame["time"] - t_k)))]
    slopes = table.slopes()
    cna = np.interp(row["mach"], slopes["mach"], slopes["CN_alpha"])
    s_ref, d = vehicle.reference_area, vehicle.reference_diameter
    cm_alpha = cna * (row["cg"] - row["x_np"]) / d
    c2 = -cm_alpha * row["dynamic_pressure"] * s_ref * d
    c1 = -row["cm_damping"] * row["dynamic_pressure"] * s_ref * d * d / (2 * row["airspeed"])
    inertia = row["pitch_inertia"]
    eta = math.sqrt(4 * c2 * inertia - c1 * c1) / (2 * inertia)
    assert 2 * math.pi / period == pytest.approx(eta, rel=0.05)


# --------------------------------------------------------------------------- bookkeeping
def test_events_come_in_flight_order(m4):
    vehicle, table = m4
    res = fly(vehicle, table, FIT)
    e = {k: v["time_s"] for k, v in res.events.items()}
    assert set(e) == {"rail_exit", "burnout", "max_q", "max_mach", "apogee"}
    assert 0 < e["rail_exit"] < e["burnout"] < e["apogee"]
    assert e["rail_exit"] < e["max_q"] < e["apogee"]
    assert e["rail_exit"] < e["max_mach"] < e["apogee"]
    assert list(res.events) == sorted(res.events, key=lambda k: res.events[k]["time_s"])
    s = res.summary()
    assert s["max_mach"] >= res.frame["mach"].max() - 1e-9
    assert s["apogee_m"] >= res.frame["altitude"].max() - 1e-6
    assert s["status"] == "apogee" and s["left_rail"]


def test_flights_are_deterministic(m4):
    vehicle, table = m4
    a = fly(vehicle, table, FIT)
    b = fly(vehicle, table, FIT)
    pd.testing.assert_frame_equal(a.frame, b.frame, check_exact=True)
    assert a.events == b.events
    assert a.to_csv() == b.to_csv()


def test_default_tolerances_are_converged(m4, monkeypatch):
    """The speed-chosen tolerances keep the apogee within 1e-4 of a tight integration."""
    vehicle, table = m4
    pf = prepare_flight(vehicle, table, FIT)
    default = fly_prepared(pf).summary()
    monkeypatch.setattr(trajectory, "RTOL", 1e-10)
    monkeypatch.setattr(trajectory, "ATOL", (1e-6,) * 6)
    tight = fly_prepared(pf).summary()
    assert default["apogee_m"] == pytest.approx(tight["apogee_m"], rel=1e-4)
    assert default["max_mach"] == pytest.approx(tight["max_mach"], rel=1e-5)


def test_output_columns_and_csv(m4, tmp_path):
    vehicle, table = m4
    res = fly(vehicle, table, FIT)
    for column in ("time", "x", "altitude", "u", "w", "theta", "q", "alpha",
                   "flight_path_angle", "speed", "mach", "dynamic_pressure", "thrust", "mass",
                   "cg", "pitch_inertia", "cn", "cd", "static_margin", "reynolds_per_m"):
        assert column in res.frame.columns
        assert column in res.units
    path = tmp_path / "trajectory.csv"
    res.to_csv(path)
    back = pd.read_csv(path)
    assert len(back) == len(res.frame)
    assert back["altitude"].max() == pytest.approx(res.frame["altitude"].max(), rel=1e-8)


def test_bad_arguments_are_input_errors(m4):
    from aerorep.errors import InputError

    vehicle, table = m4
    with pytest.raises(InputError):
        fly(vehicle, table, None)  # the vehicle file has no drag override
    with pytest.raises(InputError):
        fly(vehicle, table, FIT, pitch_kick=(-1.0, 0.1))
    with pytest.raises(InputError):
        fly(vehicle, table, FIT, max_time=0.0)
