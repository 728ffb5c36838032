"""Static margin (14.3-3), positive-stable sign, and its agreement with C_m_alpha / C_N_alpha."""

from pathlib import Path

import numpy as np
import pytest

import aerorep
from aerorep.results import compute_results
from aerorep.stability.static import static_margin

ROOT = Path(__file__).resolve().parents[2]


def test_sign_and_units():
    assert static_margin(1.6, 1.3, 0.1) == pytest.approx(3.0)
    assert static_margin(1.2, 1.3, 0.1) == pytest.approx(-1.0)
    assert static_margin([1.6, 1.7], 1.3, 0.1) == pytest.approx([3.0, 4.0])


def test_margin_equals_minus_cm_alpha_over_cn_alpha():
    """(14.3-3): (x_cm - x_np)/d = C_m_alpha / C_N_alpha, so the margin is its negative."""
    results = compute_results(aerorep.load_vehicle(ROOT / "vehicles" / "hpr_k650.yaml"))
    row = results.design_slopes()
    assert results.static_margin_design[0] == pytest.approx(-row["Cm_alpha"] / row["CN_alpha"],
                                                            rel=1e-9)
    assert results.static_margin_min[1] <= results.static_margin_design[1]
    assert np.isfinite(results.static_margin_min).all()


def test_design_mach_source_file_flight_or_estimate(tmp_path):
    """The file's design Mach is kept; else the flight's highest Mach number; without a
    flight, the drag-free estimate (which sets the table's range)."""
    from aerorep.io.vehicle_yaml import load_vehicle
    from aerorep.performance import estimated_design_mach

    root = ROOT
    text = (root / "vehicles" / "model_rocket.yaml").read_text(encoding="utf-8")
    path = tmp_path / "given.yaml"
    path.write_text(text + "\naerodynamics: {design_mach: 0.25}\n", encoding="utf-8")
    given = compute_results(load_vehicle(path))
    assert (given.design_mach, given.design_mach_source) == (0.25, "file")
    vehicle = load_vehicle(root / "vehicles" / "model_rocket.yaml")
    flown = compute_results(vehicle)
    assert flown.design_mach_source == "flight"
    assert flown.design_mach == round(float(flown.flight.frame["mach"].max()), 2)
    assert flown.design_mach < estimated_design_mach(vehicle)  # drag slows it
    unflown = compute_results(vehicle, fly=False)
    assert unflown.design_mach_source == "estimate"
    assert unflown.design_mach == estimated_design_mach(vehicle)
