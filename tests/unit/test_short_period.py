"""Tests of aerorep.stability.short_period: (14.3-4) to (14.3-10) against closed forms.

Tolerances and their reasons:

* EXACT = 1e-12 (relative): closed-form arithmetic, round-off only.
* POLES = 1e-9: python-control computes the poles as eigenvalues of A
  (LAPACK), accurate to about machine epsilon times the matrix norm; the
  matrices here have norms up to ~1e2, so 1e-9 relative leaves a wide margin.
* SIM = 1e-7: python-control's step/impulse responses on a uniform grid use
  the exact (matrix-exponential) discretisation, so they differ from the
  closed form by round-off accumulated over ~1e3 steps; the settled values
  are taken where the transient, bounded by exp(-zeta omega_n t), is below
  1e-12 of the final value.
"""

from __future__ import annotations

import math
from pathlib import Path

import control
import numpy as np
import pandas as pd
import pytest

import aerorep
from aerorep.errors import InputError
from aerorep.stability.short_period import (
    INPUTS,
    OUTPUTS,
    STATES,
    frequency_response,
    short_period_coefficients,
    short_period_history,
    short_period_modes,
    short_period_system,
    step_and_impulse,
    system_damping,
    thrust_misalignment_moment,
    trim_angle_of_attack,
)

ROOT = Path(__file__).resolve().parents[2]
EXACT = 1e-12
POLES = 1e-9
SIM = 1e-7
LN2 = math.log(2.0)
D = 0.098
S = math.pi * D * D / 4


def oscillator(i=2.0, wn=5.0, zeta=0.04):
    """c1, c2 of I s^2 + c1 s + c2 with the given natural frequency and damping ratio."""
    return 2.0 * zeta * wn * i, wn * wn * i, i


# -- (14.3-8), (14.3-10): the constant-coefficient oscillator -----------------------------------
def test_lightly_damped_oscillator_closed_forms():
    c1, c2, i = oscillator(i=2.0, wn=5.0, zeta=0.04)    # c1 = 0.8 N m s, c2 = 50 N m
    m = short_period_modes(c1, c2, i)
    wd = 5.0 * math.sqrt(1 - 0.04**2)
    assert m.natural_frequency_rad_s == pytest.approx(5.0, rel=EXACT)
    assert m.damping_ratio == pytest.approx(0.04, rel=EXACT)
    assert m.damped_frequency_rad_s == pytest.approx(wd, rel=EXACT)
    # textbook forms and the chapter's own: T1/2 = 2 I ln2 / c1, P = 4 pi I / sqrt(4 c2 I - c1^2)
    assert m.time_to_half_s == pytest.approx(LN2 / (0.04 * 5.0), rel=EXACT)
    assert m.time_to_half_s == pytest.approx(2 * i * LN2 / c1, rel=EXACT)
    assert m.period_s == pytest.approx(2 * math.pi / wd, rel=EXACT)
    assert m.period_s == pytest.approx(4 * math.pi * i / math.sqrt(4 * c2 * i - c1**2), rel=EXACT)
    assert m.pole_1 == pytest.approx(complex(-0.2, wd), rel=EXACT)
    assert m.pole_2 == pytest.approx(complex(-0.2, -wd), rel=EXACT)
    assert bool(m.oscillatory) and bool(m.stable) and not bool(m.statically_unstable)
    assert np.isnan(m.time_to_double_s)


def test_undamped_period_and_neutral_amplitude():
    # chapter: c1 = 0 gives P = 2 pi sqrt(I / c2); the amplitude neither halves nor doubles
    m = short_period_modes(0.0, 50.0, 2.0)
    assert m.period_s == pytest.approx(2 * math.pi * math.sqrt(2.0 / 50.0), rel=EXACT)
    assert m.damping_ratio == 0.0
    assert m.time_to_half_s == math.inf and m.time_to_double_s == math.inf
    assert not bool(m.stable)


def test_overdamped_real_poles():
    c1, c2, i = 30.0, 50.0, 2.0           # c1^2 = 900 > 4 c2 I = 400
    m = short_period_modes(c1, c2, i)
    slow = (-30 + math.sqrt(500)) / 4
    fast = (-30 - math.sqrt(500)) / 4
    assert m.pole_1 == pytest.approx(slow, rel=EXACT) and m.pole_1.imag == 0.0
    assert m.pole_2 == pytest.approx(fast, rel=EXACT)
    assert m.damping_ratio == pytest.approx(30 / (2 * math.sqrt(100)), rel=EXACT)  # 1.5
    assert not bool(m.oscillatory) and bool(m.stable)
    assert np.isnan(m.period_s) and np.isnan(m.damped_frequency_rad_s)
    assert m.time_to_half_s == pytest.approx(LN2 / -slow, rel=EXACT)   # the slow pole dominates


def test_statically_unstable_flagged():
    c1, c2, i = 0.8, -10.0, 2.0
    m = short_period_modes(c1, c2, i)
    grow = (-c1 + math.sqrt(c1 * c1 + 4 * 10 * i)) / (2 * i)
    assert bool(m.statically_unstable) and not bool(m.stable) and not bool(m.oscillatory)
    assert np.isnan(m.natural_frequency_rad_s) and np.isnan(m.damping_ratio)
    assert np.isnan(m.period_s) and np.isnan(m.time_to_half_s)
    assert m.time_to_double_s == pytest.approx(LN2 / grow, rel=EXACT)
    # neutral static stability (c2 = 0, e.g. on the pad) is flagged too
    assert bool(short_period_modes(0.8, 0.0, 2.0).statically_unstable)


def test_dynamically_unstable_negative_damping():
    m = short_period_modes(-0.8, 50.0, 2.0)
    assert not bool(m.statically_unstable) and not bool(m.stable) and bool(m.oscillatory)
    assert m.damping_ratio == pytest.approx(-0.04, rel=EXACT)
    assert m.time_to_double_s == pytest.approx(2 * 2.0 * LN2 / 0.8, rel=EXACT)
    assert np.isnan(m.time_to_half_s)


def test_modes_vectorised_by_broadcasting():
    c1 = np.array([[-0.8], [0.0], [0.8], [30.0]])        # (4, 1)
    c2 = np.array([-10.0, 0.0, 50.0])                    # (3,)
    m = short_period_modes(c1, c2, 2.0)
    assert m.pole_1.shape == m.period_s.shape == m.stable.shape == (4, 3)
    for a in range(4):
        for b in range(3):
            one = short_period_modes(c1[a, 0], c2[b], 2.0)
            for name in ("pole_1", "pole_2", "natural_frequency_rad_s", "damping_ratio",
                         "time_to_half_s", "time_to_double_s", "period_s"):
                np.testing.assert_array_equal(getattr(m, name)[a, b], getattr(one, name))


def test_modes_refuse_nonpositive_inertia():
    with pytest.raises(InputError):
        short_period_modes(1.0, 1.0, 0.0)


# -- (14.3-9) ----------------------------------------------------------------------------------
BASE = {"speed_m_s": 200.0, "density_kg_m3": 1.0, "reference_area_m2": S,
        "reference_length_m": D, "pitch_inertia_rate_kg_m2_s": -0.3, "mass_flow_kg_s": 1.5,
        "x_cg_m": 1.3, "x_exit_m": 2.3, "cm_damping_per_rad": -40.0, "cn_alpha_per_rad": 10.0,
        "x_np_m": 1.6}


def test_coefficients_closed_form():
    c = short_period_coefficients(**BASE)
    q_bar = 0.5 * 1.0 * 200.0**2
    aero = 40.0 * q_bar * S * D * D / (2 * 200.0)
    jet = 1.5 * (2.3 - 1.3) ** 2
    assert c.dynamic_pressure_pa == pytest.approx(q_bar, rel=EXACT)
    assert c.aerodynamic_damping_n_m_s == pytest.approx(aero, rel=EXACT)
    assert c.jet_damping_n_m_s == pytest.approx(jet, rel=EXACT)
    assert c.c1_n_m_s == pytest.approx(-0.3 + jet + aero, rel=EXACT)
    # (14.3-2): C_m_alpha = C_N_alpha (x_cm - x_np)/d; c2 = -C_m_alpha q S d = C_N_alpha q S (x_np - x_cm)
    assert c.cm_alpha_per_rad == pytest.approx(10.0 * (1.3 - 1.6) / D, rel=EXACT)
    assert c.c2_n_m == pytest.approx(10.0 * q_bar * S * 0.3, rel=EXACT)


def test_cm_alpha_input_equals_neutral_point_input():
    via_np = short_period_coefficients(**BASE)
    base = {k: v for k, v in BASE.items() if k not in ("cn_alpha_per_rad", "x_np_m")}
    via_cma = short_period_coefficients(**base, cm_alpha_per_rad=10.0 * (1.3 - 1.6) / D)
    assert via_cma.c2_n_m == pytest.approx(via_np.c2_n_m, rel=EXACT)
    with pytest.raises(InputError):
        short_period_coefficients(**BASE, cm_alpha_per_rad=-1.0)      # both given
    with pytest.raises(InputError):
        short_period_coefficients(**base)                             # neither


def test_jet_damping_sign_burning_adds_damping():
    coast = short_period_coefficients(**{**BASE, "mass_flow_kg_s": 0.0,
                                         "pitch_inertia_rate_kg_m2_s": 0.0})
    burn = short_period_coefficients(**{**BASE, "pitch_inertia_rate_kg_m2_s": 0.0})
    assert burn.jet_damping_n_m_s > 0.0
    assert burn.c1_n_m_s - coast.c1_n_m_s == pytest.approx(1.5 * 1.0**2, rel=EXACT)
    # the jet damps whichever side of the cg the exit is (the arm is squared)
    fwd = short_period_coefficients(**{**BASE, "x_exit_m": 0.3, "pitch_inertia_rate_kg_m2_s": 0.0})
    assert fwd.c1_n_m_s == pytest.approx(burn.c1_n_m_s, rel=EXACT)
    # the chapter's inertia-rate term lowers c1 while burning (dI/dt < 0); it can be dropped
    with_idot = short_period_coefficients(**BASE)
    without = short_period_coefficients(**BASE, include_inertia_rate=False)
    assert with_idot.c1_n_m_s == pytest.approx(without.c1_n_m_s - 0.3, rel=EXACT)
    assert without.inertia_rate_n_m_s == 0.0


def test_burning_adds_damping_with_a_real_motor():
    """hpr_k650 mid-burn: m_dot (x_e - x_cg)^2 outweighs the (negative) dI/dt of (14.3-9).

    The propellant burns nearer the cg than the nozzle exit, so the jet's
    moment of the mass flow exceeds the loss of inertia: net damping > 0.
    """
    vehicle = aerorep.load_vehicle(ROOT / "vehicles" / "hpr_k650.yaml")
    burn = vehicle.motor.burn_time
    props = aerorep.mass_properties(vehicle, [0.25 * burn, 0.5 * burn, 0.75 * burn])
    assert np.all(props.mass_flow > 0) and np.all(props.pitch_inertia_rate < 0)
    common = {"speed_m_s": 0.0, "density_kg_m3": 1.2, "reference_area_m2": S,
              "reference_length_m": D, "pitch_inertia_rate_kg_m2_s": props.pitch_inertia_rate,
              "x_cg_m": props.cg, "x_exit_m": vehicle.propulsion.nozzle_exit,
              "cm_damping_per_rad": 0.0, "cm_alpha_per_rad": -5.0}
    burning = short_period_coefficients(**common, mass_flow_kg_s=props.mass_flow)
    assert np.all(burning.c1_n_m_s > 0.0)


def test_zero_speed_gives_no_aerodynamic_terms():
    c = short_period_coefficients(**{**BASE, "speed_m_s": 0.0})
    assert c.aerodynamic_damping_n_m_s == 0.0 and c.c2_n_m == 0.0
    assert c.c1_n_m_s == pytest.approx(-0.3 + 1.5, rel=EXACT)


def test_coefficients_broadcast():
    v = np.array([50.0, 100.0, 200.0])
    c = short_period_coefficients(**{**BASE, "speed_m_s": v, "x_cg_m": np.array([[1.2], [1.3]])})
    assert c.c1_n_m_s.shape == c.c2_n_m.shape == c.jet_damping_n_m_s.shape == (2, 3)
    # aerodynamic damping ~ V, stiffness ~ V^2
    assert c.aerodynamic_damping_n_m_s[0, 2] / c.aerodynamic_damping_n_m_s[0, 0] == \
        pytest.approx(4.0, rel=EXACT)
    assert c.c2_n_m[1, 2] / c.c2_n_m[1, 0] == pytest.approx(16.0, rel=EXACT)


def test_coefficients_refuse_negative_mass_flow():
    with pytest.raises(InputError):
        short_period_coefficients(**{**BASE, "mass_flow_kg_s": -1.0})


# -- (14.3-4), (14.3-7) ------------------------------------------------------------------------
def test_misalignment_moment_sign_and_size():
    # eps > 0 pushes the tail down: nose up, F sin(eps) on the arm x_exit - x_cg
    m = thrust_misalignment_moment(thrust_n=1000.0, misalignment_rad=0.01, x_cg_m=1.3,
                                   x_exit_m=2.3)
    assert m == pytest.approx(1000.0 * math.sin(0.01) * 1.0, rel=EXACT)
    # exit offset z_e (down) with axial thrust: (14.3-4) z_e F_x
    off = thrust_misalignment_moment(thrust_n=1000.0, misalignment_rad=0.0, x_cg_m=1.3,
                                     x_exit_m=2.3, exit_offset_m=0.002)
    assert off == pytest.approx(2.0, rel=EXACT)


def test_trim_angle():
    q_bar, cma = 20_000.0, -30.0
    alpha = trim_angle_of_attack(misalignment_moment_n_m=5.0, cm_alpha_per_rad=cma,
                                 dynamic_pressure_pa=q_bar, reference_area_m2=S,
                                 reference_length_m=D)
    assert alpha == pytest.approx(-5.0 / (cma * q_bar * S * D), rel=EXACT)
    assert alpha > 0       # a nose-up moment trims nose up on a stable vehicle
    unstable = trim_angle_of_attack(misalignment_moment_n_m=[5.0, 5.0],
                                    cm_alpha_per_rad=[1.0, -1.0],
                                    dynamic_pressure_pa=[q_bar, 0.0], reference_area_m2=S,
                                    reference_length_m=D)
    assert np.isnan(unstable).all()     # no stable trim: C_m_alpha > 0, or q_bar = 0


# -- the state-space model ---------------------------------------------------------------------
@pytest.mark.parametrize("c1, c2", [(0.8, 50.0), (30.0, 50.0), (0.8, -10.0), (-0.8, 50.0)])
def test_python_control_poles_equal_chapter_poles(c1, c2):
    sys = short_period_system(c1_n_m_s=c1, c2_n_m=c2, pitch_inertia_kg_m2=2.0, speed_m_s=150.0)
    m = short_period_modes(c1, c2, 2.0)
    got = np.sort_complex(control.poles(sys))
    want = np.sort_complex(np.array([m.pole_1, m.pole_2]))
    np.testing.assert_allclose(got, want, rtol=POLES, atol=POLES)


def test_system_names_and_damp():
    c1, c2, i = oscillator()
    sys = short_period_system(c1_n_m_s=c1, c2_n_m=c2, pitch_inertia_kg_m2=i, speed_m_s=150.0,
                              name="rail_exit")
    assert sys.state_labels == list(STATES) == ["alpha", "q"]
    assert sys.input_labels == list(INPUTS) == ["misalignment_moment", "gust_speed"]
    assert sys.output_labels == list(OUTPUTS)
    assert sys.name == "rail_exit"
    wn, zeta, _ = system_damping(sys)
    np.testing.assert_allclose(wn, 5.0, rtol=POLES)
    np.testing.assert_allclose(zeta, 0.04, rtol=POLES)


def test_step_settles_at_trim_angle():
    """Step in (M_T)_y: alpha -> alpha_e of (14.3-7), q -> 0."""
    q_bar, cma, i, v = 20_000.0, -30.0, 2.0, 200.0
    c2 = -cma * q_bar * S * D
    c1 = 2 * 0.5 * math.sqrt(c2 * i)            # zeta = 0.5
    sys = short_period_system(c1_n_m_s=c1, c2_n_m=c2, pitch_inertia_kg_m2=i, speed_m_s=v)
    wn = math.sqrt(c2 / i)
    t_end = 30.0 / (0.5 * wn)                   # exp(-30) ~ 1e-13 transient left
    step, impulse = step_and_impulse(sys, t_end, n_points=2001)
    trim = trim_angle_of_attack(misalignment_moment_n_m=1.0, cm_alpha_per_rad=cma,
                                dynamic_pressure_pa=q_bar, reference_area_m2=S,
                                reference_length_m=D)
    assert step.outputs.shape == (2, 2, 2001)
    assert step.outputs[0, 0, -1] == pytest.approx(float(trim), rel=SIM)
    assert step.outputs[1, 0, -1] == pytest.approx(0.0, abs=SIM * float(trim) * wn)
    # a unit gust step: the vehicle turns into it until the air meets it at alpha + w/V = 0
    assert step.outputs[0, 1, -1] == pytest.approx(-1.0 / v, rel=SIM)
    # impulse of (M_T)_y: alpha = exp(-sigma t) sin(wd t) / (I wd)
    sigma, wd = 0.5 * wn, wn * math.sqrt(1 - 0.25)
    t = impulse.time
    expected = np.exp(-sigma * t) * np.sin(wd * t) / (i * wd)
    np.testing.assert_allclose(impulse.outputs[0, 0], expected, rtol=0,
                               atol=SIM * np.max(np.abs(expected)))


def test_frequency_response_closed_form():
    c1, c2, i = oscillator()
    sys = short_period_system(c1_n_m_s=c1, c2_n_m=c2, pitch_inertia_kg_m2=i, speed_m_s=150.0)
    w = np.array([0.5, 5.0, 50.0])
    fr = frequency_response(sys, w)
    expected = 1.0 / (c2 - i * w**2 + 1j * c1 * w)          # alpha / (M_T)_y
    np.testing.assert_allclose(fr.complex[0, 0], expected, rtol=POLES)


def test_flight_path_term_option():
    c1, c2, i, v, m, cnaqs, thrust = 0.8, 50.0, 2.0, 150.0, 12.0, 900.0, 300.0
    z = (cnaqs + thrust) / (m * v)
    sys = short_period_system(c1_n_m_s=c1, c2_n_m=c2, pitch_inertia_kg_m2=i, speed_m_s=v,
                              flight_path_term=True, normal_force_slope_n_per_rad=cnaqs,
                              mass_kg=m, thrust_n=thrust)
    want = np.sort_complex(np.roots([1.0, c1 / i + z, c2 / i + z * c1 / i]))
    np.testing.assert_allclose(np.sort_complex(control.poles(sys)), want, rtol=POLES)
    # more damping than the chapter's model: the path turns and takes up part of alpha
    assert -np.max(control.poles(sys).real) > c1 / (2 * i)
    with pytest.raises(InputError):
        short_period_system(c1_n_m_s=c1, c2_n_m=c2, pitch_inertia_kg_m2=i, speed_m_s=v,
                            flight_path_term=True)


# -- along the flight ---------------------------------------------------------------------------
def flight_samples(n=5):
    t = np.linspace(0.0, 4.0, n)
    return pd.DataFrame({
        "time_s": t,
        "speed_m_s": 50.0 + 40.0 * t,
        "density_kg_m3": 1.2 - 0.02 * t,
        "pitch_inertia_kg_m2": 5.0 - 0.1 * t,
        "pitch_inertia_rate_kg_m2_s": np.full(n, -0.1),
        "mass_flow_kg_s": np.where(t < 3.0, 1.0, 0.0),
        "x_cg_m": 1.30 - 0.01 * t,
        "Cm_damping": np.full(n, -50.0),
        "CN_alpha": np.full(n, 11.0),
        "x_np_m": np.full(n, 1.65),
        "thrust_n": np.where(t < 3.0, 600.0, 0.0),
        "mass_kg": 12.0 - t,
        "mach": t,                                  # extra columns are ignored
    })


def test_history_matches_the_scalar_functions():
    df = flight_samples()
    h = short_period_history(df, reference_area_m2=S, reference_length_m=D, x_exit_m=2.3,
                             thrust_misalignment_rad=0.002)
    assert len(h) == 5
    k = 2
    r = df.iloc[k]
    c = short_period_coefficients(
        speed_m_s=r.speed_m_s, density_kg_m3=r.density_kg_m3, reference_area_m2=S,
        reference_length_m=D, pitch_inertia_rate_kg_m2_s=r.pitch_inertia_rate_kg_m2_s,
        mass_flow_kg_s=r.mass_flow_kg_s, x_cg_m=r.x_cg_m, x_exit_m=2.3,
        cm_damping_per_rad=r.Cm_damping, cn_alpha_per_rad=r.CN_alpha,
        x_np_m=r.x_np_m)
    m = short_period_modes(c.c1_n_m_s, c.c2_n_m, r.pitch_inertia_kg_m2)
    assert h.c1_n_m_s[k] == pytest.approx(float(c.c1_n_m_s), rel=EXACT)
    assert h.c2_n_m[k] == pytest.approx(float(c.c2_n_m), rel=EXACT)
    assert h.natural_frequency_rad_s[k] == pytest.approx(float(m.natural_frequency_rad_s),
                                                         rel=EXACT)
    assert h.pole_1_imag_rad_s[k] == pytest.approx(float(m.pole_1.imag), rel=EXACT)
    moment = 600.0 * math.sin(0.002) * (2.3 - r.x_cg_m)
    assert h.misalignment_moment_n_m[k] == pytest.approx(moment, rel=EXACT)
    assert h.trim_alpha_rad[k] == pytest.approx(moment / float(c.c2_n_m), rel=EXACT)
    assert h.trim_alpha_rad[-1] == 0.0                      # no thrust after burnout
    assert h.jet_damping_n_m_s[-1] == 0.0

    frame = h.to_frame()
    for col in ("time_s", "c1_n_m_s", "c2_n_m", "pole_1_real_1_s", "pole_1_imag_rad_s",
                "natural_frequency_rad_s", "damping_ratio", "time_to_half_s", "period_s",
                "trim_alpha_rad", "statically_unstable"):
        assert col in frame.columns
    assert len(frame) == 5
    assert h.row(k)["c2_n_m"] == pytest.approx(float(c.c2_n_m), rel=EXACT)
    assert h.index_at(2.1) == 2


def test_history_at_interpolates_coefficients():
    h = short_period_history(flight_samples(), reference_area_m2=S, reference_length_m=D,
                             x_exit_m=2.3)
    mid = h.at(1.5)                                       # halfway between samples 1 and 2
    want = short_period_modes(0.5 * (h.c1_n_m_s[1] + h.c1_n_m_s[2]),
                              0.5 * (h.c2_n_m[1] + h.c2_n_m[2]),
                              0.5 * (h.pitch_inertia_kg_m2[1] + h.pitch_inertia_kg_m2[2]))
    assert mid.natural_frequency_rad_s == pytest.approx(float(want.natural_frequency_rad_s),
                                                        rel=EXACT)
    at_sample = h.at(2.0)
    assert at_sample.damping_ratio == pytest.approx(h.damping_ratio[2], rel=EXACT)
    sys = h.system_at(2.0)
    np.testing.assert_allclose(np.sort_complex(control.poles(sys)),
                               np.sort_complex([h.pole_1_real_1_s[2] + 1j * h.pole_1_imag_rad_s[2],
                                                h.pole_2_real_1_s[2] + 1j * h.pole_2_imag_rad_s[2]]),
                               rtol=POLES)
    h.system_at(2.0, flight_path_term=True)              # has mass_kg and CN_alpha
    with pytest.raises(InputError):
        h.at(5.0)


def test_history_flags_a_statically_unstable_sample():
    df = flight_samples()
    df.loc[4, "x_np_m"] = 1.0                            # np ahead of the cg at the end
    h = short_period_history(df, reference_area_m2=S, reference_length_m=D, x_exit_m=2.3)
    assert list(h.statically_unstable) == [False, False, False, False, True]
    assert np.isnan(h.period_s[4]) and np.isnan(h.natural_frequency_rad_s[4])
    assert h.time_to_double_s[4] > 0


def test_history_stiffness_from_cm_alpha():
    df = flight_samples()
    via_np = short_period_history(df, reference_area_m2=S, reference_length_m=D, x_exit_m=2.3)
    df2 = df.drop(columns=["x_np_m"]).assign(Cm_alpha=11.0 * (df.x_cg_m - 1.65) / D)
    via_cma = short_period_history(df2, reference_area_m2=S, reference_length_m=D, x_exit_m=2.3)
    np.testing.assert_allclose(via_cma.c2_n_m, via_np.c2_n_m, rtol=EXACT)


@pytest.mark.parametrize("change", [
    lambda df: df.drop(columns=["Cm_damping"]),
    lambda df: df.assign(Cm_alpha=-1.0),                  # both x_np_m and Cm_alpha
    lambda df: df.drop(columns=["x_np_m"]),               # neither
    lambda df: df.drop(columns=["CN_alpha"]),             # x_np_m without CN_alpha
    lambda df: df.assign(time_s=df.time_s[::-1].to_numpy()),
    lambda df: df.iloc[0:0],
])
def test_history_refuses_bad_samples(change):
    with pytest.raises(InputError):
        short_period_history(change(flight_samples()), reference_area_m2=S,
                             reference_length_m=D, x_exit_m=2.3)


@pytest.mark.parametrize("flight_path_term", [False, True])
def test_a_gust_step_weathercocks_the_body_to_minus_wg_over_v(flight_path_term):
    """Closed form behind the report's gust figures: after a step w_g the stiffness drives
    the angle the air meets, alpha + w_g/V, back to 0, so the body's alpha settles at
    -w_g/V (the final value of (14.3-5b) with the gust's equivalent angle); the report
    plots alpha + w_g/V, which starts at w_g/V and returns to 0."""
    v = 250.0
    system = short_period_system(c1_n_m_s=40.0, c2_n_m=2.0e4, pitch_inertia_kg_m2=5.0,
                                 speed_m_s=v, flight_path_term=flight_path_term,
                                 normal_force_slope_n_per_rad=3.0e4, mass_kg=20.0,
                                 thrust_n=1000.0)
    step, _ = step_and_impulse(system, 20.0)
    alpha = np.asarray(step.outputs)[0, 1, :]  # output alpha, input w_g
    air = alpha + 1.0 / v
    assert air[0] == pytest.approx(1.0 / v, rel=1e-9)
    assert alpha[-1] == pytest.approx(-1.0 / v, rel=1e-4)
    assert abs(air[-1]) < 1e-4 / v
