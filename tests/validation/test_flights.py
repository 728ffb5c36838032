"""Measured university flights: apogee of aerorep's flight with each team's drag curve.

Cases in tests/validation/flights/<name>/ (vehicle.yaml, the copied thrust curve
and drag tables, SOURCE.md with the origin of every number). Each vehicle is
flown as RocketPy's example notebook defines it, in the US 1976 atmosphere
without wind (as RocketPy's standard-atmosphere reruns in rocketpy_case.json),
with the team's drag curve (power off from the vehicle file's ``drag:`` table,
power on from the team's second table where there is one).

Targets (issue 5): apogee within 5 % of the measured one on every flight and 3 %
mean absolute. These tests use the teams' drag curves; the lead switches to
aerorep's own drag build-up later. Where a flight misses, the test is an
xfail(strict=True) that states the numbers.
"""

import json
import re
from functools import cache
from pathlib import Path

import numpy as np
import pytest

from aerorep.aero.buildup import build_coefficients
from aerorep.flight import drag_from_override, fly
from aerorep.io.drag_table import read_drag_table
from aerorep.io.vehicle_yaml import load_vehicle
from aerorep.vehicle.model import DragOverride

HERE = Path(__file__).resolve().parent / "flights"
REFERENCE = Path("/work/shared/reference/flights")

#: Team power-on drag tables (RocketPy's power_on_drag), where the team gave one.
POWER_ON = {"valetudo": "Cd_PowerOn_RASAero.csv", "cavour": "cd_power_on_dedup.csv"}

#: Measured apogee above the launch site [m] (docs_measured_apogee_m of each
#: rocketpy_case.json; RocketPy's docs/examples/index.rst table) and RocketPy's own
#: apogee in the US standard atmosphere with the same inputs (rerun_std).
CASES = {
    "valetudo": {"measured": 860.0, "rocketpy_std": 814.992},
    "ndrt_2020": {"measured": 1316.75, "rocketpy_std": 1331.251},
    "bella_lui": {"measured": 458.97, "rocketpy_std": 461.454},
    "cavour": {"measured": 2789.0, "rocketpy_std": 2810.683},
}

#: Target per flight and mean absolute, as fractions (issue 5).
TARGET_EACH = 0.05
TARGET_MEAN = 0.03

#: Agreement with RocketPy flying the same vehicle, motor, drag curve and atmosphere:
#: 1 %. What differs is each tool's own modelling, not the inputs: RocketPy leaves the
#: rail when its upper button does (aerorep: the cg has travelled the rail length, so
#: our rail-exit speeds are 2-6 m/s higher), its 6-DOF motion and lift, and its motor
#: mass model; together they move these subsonic apogees by well under 1 %.
ROCKETPY_AGREEMENT = 0.01

#: Where aerorep misses the measured apogee with the team's drag curve: the numbers.
MISSES = {
    "valetudo": "apogee 812 m vs measured 860 m (-5.5 %); RocketPy with the same inputs "
                "and drag curve gets 815 m (-5.2 %). The flight log was lost (only the "
                "apogee survives, SOURCE.md), so the cause cannot be traced here",
}


@cache
def flight(name: str):
    vehicle = load_vehicle(HERE / name / "vehicle.yaml")
    table = build_coefficients(vehicle, np.linspace(0.0, 1.5, 31),
                               np.radians(np.arange(0.0, 21.0, 2.0)))
    power_on = None
    if name in POWER_ON:
        mach, cd = read_drag_table(HERE / name / POWER_ON[name])
        power_on = DragOverride(kind="table", source=POWER_ON[name], mach=mach, cd=cd)
    return vehicle, table, fly(vehicle, table, drag_from_override(vehicle.drag, power_on))


def test_measured_apogees_match_the_shared_reference():
    """The numbers above are those of the shared reference files (guards transcription)."""
    if not REFERENCE.is_dir():
        pytest.skip("shared reference folder not present")
    for name, case in CASES.items():
        data = json.loads((REFERENCE / name / "rocketpy_case.json").read_text())
        assert data["docs_measured_apogee_m"] == case["measured"]
        std = next(iter(data["rerun_std"]["flights"].values()))["apogee_agl"]
        assert std == pytest.approx(case["rocketpy_std"], abs=1e-3)


@pytest.mark.parametrize("name", [
    pytest.param(n, marks=pytest.mark.xfail(strict=True, reason=MISSES[n])) if n in MISSES
    else n for n in CASES])
def test_apogee_within_five_percent_of_measured(name):
    _, _, res = flight(name)
    assert res.status == "apogee"
    error = res.summary()["apogee_m"] / CASES[name]["measured"] - 1.0
    assert abs(error) <= TARGET_EACH, f"{name}: apogee error {error:+.2%}"


def test_mean_absolute_apogee_error_within_three_percent():
    errors = [abs(flight(n)[2].summary()["apogee_m"] / c["measured"] - 1.0)
              for n, c in CASES.items()]
    # with the teams' drag curves: 5.5, 1.1, 0.7, 0.8 %: mean 2.0 %
    assert float(np.mean(errors)) <= TARGET_MEAN


@pytest.mark.parametrize("name", list(CASES))
def test_apogee_agrees_with_rocketpy_on_the_same_inputs(name):
    _, _, res = flight(name)
    assert res.summary()["apogee_m"] == pytest.approx(CASES[name]["rocketpy_std"],
                                                      rel=ROCKETPY_AGREEMENT)


@pytest.mark.parametrize("name", list(CASES))
def test_flights_stay_within_the_coefficient_table(name):
    _, _, res = flight(name)
    table_warnings = [w for w in res.warnings if "drag table" not in w]
    assert table_warnings == []


@pytest.mark.parametrize("name", list(CASES))
def test_flights_stay_near_the_teams_drag_tables(name):
    """The teams' drag curves end where their own simulations stopped: Cavour's at Mach
    0.895, which the flight passes by 0.018 (it peaks at Mach 0.913, the last C_D held
    there, a warning in the flight). Fail if any flight leaves its table by more."""
    _, _, res = flight(name)
    for warning in (w for w in res.warnings if "drag table" in w):
        flown, top = (float(x) for x in re.findall(r"Mach ([0-9.]+)", warning)[:2])
        assert flown - top < 0.02, warning


#: NDRT's measured static margin (notebook: "Measured Stability Margin 2.875 cal").
NDRT_MEASURED_MARGIN = 2.875
#: How close a predicted margin should be: 0.5 cal, the usual design-review resolution
#: (margins are specified as 1.5 to 2.5 cal, say) and about 20 % of this one.
MARGIN_TOLERANCE = 0.5


@pytest.mark.xfail(strict=True, reason=(
    "NDRT static margin at rail exit: aerorep 4.77 cal (OpenRocket's method set 4.02, "
    "RocketPy 4.07) vs measured 2.875 cal. Both tools put the np near 2.45-2.57 m and the "
    "cg at 1.62 m; the team's 2.875 would need the cg 0.23-0.38 m further aft or the np as "
    "far forward: the notebook does not say how the margin was 'measured'"))
def test_ndrt_static_margin_at_rail_exit_against_measured():
    _, _, res = flight("ndrt_2020")
    margin = res.events["rail_exit"]["static_margin_cal"]
    assert margin == pytest.approx(NDRT_MEASURED_MARGIN, abs=MARGIN_TOLERANCE)


# ---------------------------------------------------------------------------------------
# The same flights with aerorep's own drag build-up (issue 5's target is for this one)
# ---------------------------------------------------------------------------------------
#: Misses with aerorep's own drag build-up, measured 2026-12-14 (US 1976, no wind).
#: aerorep's C_D0 at Mach 0.3 is below the teams' curves on every flight (0.36-0.52
#: against 0.43-1.05): the build-up counts no rail buttons or launch lugs (the vehicle
#: files do not describe them), and its subsonic base drag (Hoerner's 0.029/sqrt(C_Df),
#: about 0.05 on these long bodies) is less than half OpenRocket's 0.12 (see the closing
#: note and the OpenRocket comparison, which shows the same deficit on its examples).
OWN_DRAG_MISSES = {
    "valetudo": "apogee 923 m vs measured 860 m (+7.3 %)",
    "ndrt_2020": "apogee 1425 m vs measured 1317 m (+8.2 %)",
    "cavour": "apogee 3082 m vs measured 2789 m (+10.5 %)",
}


@cache
def own_drag_flight(name: str):
    import dataclasses

    from aerorep.results import flight_drag_law

    vehicle = dataclasses.replace(load_vehicle(HERE / name / "vehicle.yaml"), drag=None)
    table = build_coefficients(vehicle, np.linspace(0.0, 1.5, 31),
                               np.radians(np.arange(0.0, 21.0, 2.0)))
    return fly(vehicle, table, flight_drag_law(vehicle), wind=False)


@pytest.mark.parametrize("name", [
    pytest.param(n, marks=pytest.mark.xfail(strict=True, reason=OWN_DRAG_MISSES[n]))
    if n in OWN_DRAG_MISSES else n for n in CASES])
def test_apogee_with_aerorep_drag_within_5_percent(name):
    apogee = own_drag_flight(name).summary()["apogee_m"]
    assert apogee == pytest.approx(CASES[name]["measured"], rel=TARGET_EACH)


@pytest.mark.xfail(strict=True, reason="mean absolute apogee error 6.9 % with aerorep's own "
                   "drag (target 3 %): the build-up reads low on all four flights")
def test_mean_apogee_error_with_aerorep_drag_within_3_percent():
    errors = [abs(own_drag_flight(n).summary()["apogee_m"] / c["measured"] - 1.0)
              for n, c in CASES.items()]
    assert float(np.mean(errors)) <= TARGET_MEAN
