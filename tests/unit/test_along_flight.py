"""Stability along the flight: the linear short-period model against the non-linear flight,
and the summary figures the report and summary.json take from it.

The check of issue 5: kick the pitch rate at max dynamic pressure in the flight model,
fit frequency and damping to the response, and compare with the linear (alpha, q) model
with the normal force's flight-path term (python-control) at the middle of the fit window.
Tolerance 5 % (the issue's): the frozen-coefficient model leaves out how speed, density
and mass change over the two fitted periods.
"""

from pathlib import Path

import numpy as np
import pytest

from aerorep.io.vehicle_yaml import load_vehicle
from aerorep.results import compute_results

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module", params=["hpr_k650", "model_rocket", "sounding_rocket_m4"])
def results(request):
    return compute_results(load_vehicle(ROOT / "vehicles" / f"{request.param}.yaml"))


def test_linear_model_matches_the_nonlinear_flight_within_5_percent(results):
    check = results.nonlinear_check
    assert check is not None
    assert check.natural_frequency_rad_s == pytest.approx(check.linear_natural_frequency_rad_s,
                                                          rel=0.05)
    assert check.damping_ratio == pytest.approx(check.linear_damping_ratio, rel=0.05)
    # the chapter's fixed-path model leaves out the normal force's damping: it reads lower
    assert check.chapter_damping_ratio < check.linear_damping_ratio


def test_points_and_history_are_consistent(results):
    st = results.stability
    assert set(st.points) == {"rail_exit", "burnout", "max_q"}
    h = st.history
    z = np.asarray(h.damping_ratio)
    assert st.minimum_damping_ratio() == pytest.approx(np.nanmin(z))
    for point in st.points.values():
        assert point["natural_frequency_rad_s"] > 0
        assert point["period_s"] == pytest.approx(
            2 * np.pi / (point["natural_frequency_rad_s"]
                         * np.sqrt(1 - point["damping_ratio"] ** 2)), rel=1e-6)
    # stiffness grows with dynamic pressure: the frequency at max q beats the rail exit's
    assert st.points["max_q"]["natural_frequency_rad_s"] > st.points["rail_exit"][
        "natural_frequency_rad_s"]


def test_loss_breakdown_closes(results):
    lb = results.losses
    # ideal - gravity - drag = burnout speed up to thrust off the velocity vector
    assert abs(lb.residual) < 0.01 * lb.ideal_delta_v
    assert lb.drag_loss > 0 and lb.gravity_loss > 0


def test_roll_rate_follows_the_steady_rate_in_dense_air_and_keeps_its_spin_above(results):
    samples = results.stability.samples
    p = samples["roll_rate_rad_s"].to_numpy()
    steady = samples["steady_roll_rate_rad_s"].to_numpy()
    if not np.any(steady != 0.0):
        assert np.all(p == 0.0)  # no cant, no spin
        return
    assert p[0] == 0.0  # off the rail
    q = 0.5 * samples["density_kg_m3"].to_numpy() * samples["speed_m_s"].to_numpy() ** 2
    dense = q > 0.3 * q.max()
    # 7 %: a first-order response lags a rising steady rate by tau dp_ss/dt; on the
    # sounding rocket's boost (M 1.7, the rate still rising) that lag is 5.5 % (3.4 % with
    # independent panels faster than sound, whose damping is larger)
    np.testing.assert_allclose(p[dense], steady[dense], rtol=0.07)
    # near apogee the air is too thin to slow the spin the way the steady rate falls
    assert abs(p[-1]) > 2.0 * abs(steady[-1])
