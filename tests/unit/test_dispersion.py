"""Monte Carlo dispersion and design sweeps (aerorep.studies.dispersion, .sweep)."""

from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from support import hpr_without_dispersion

from aerorep.io.vehicle_yaml import load_vehicle
from aerorep.studies.dispersion import (clopper_pearson, covariance_ellipses,
                                        prepare_dispersion, run_dispersion, sample_cases)
from aerorep.studies.sweep import parse_vary, run_sweep

VEHICLES = Path(__file__).resolve().parents[2] / "vehicles"
DISPERSION = """
recovery: {cd_s: 1.2 m^2, deploy: apogee}
dispersion:
  thrust_scale: {normal: [1.0, 0.03]}
  thrust_misalignment: {normal: [0 deg, 0.1 deg]}
  fin_cant: {normal: [0 deg, 0.05 deg]}
  dry_mass: {normal: [6.2 kg, 0.1 kg]}
  dry_cg: {normal: [1.20 m, 0.01 m]}
  cd_scale: {normal: [1.0, 0.05]}
  launch_elevation: {normal: [85 deg, 1 deg]}
  launch_azimuth: {uniform: [0 deg, 360 deg]}
  wind_speed: {uniform: [0 m/s, 8 m/s]}
  wind_direction: {uniform: [0 deg, 360 deg]}
"""


@lru_cache(maxsize=1)
def _vehicle_and_tables():
    import shutil
    import tempfile

    folder = Path(tempfile.mkdtemp(prefix="aerorep-dispersion-"))
    try:
        shutil.copytree(VEHICLES / "motors", folder / "motors")
        path = folder / "hpr.yaml"
        path.write_text(hpr_without_dispersion() + DISPERSION)
        vehicle = load_vehicle(path)
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    return vehicle, prepare_dispersion(vehicle)


def test_samples_follow_the_distributions_and_the_seed():
    vehicle, _ = _vehicle_and_tables()
    a = sample_cases(vehicle, 4000, seed=7)
    b = sample_cases(vehicle, 4000, seed=7)
    c = sample_cases(vehicle, 100, seed=7)
    assert np.array_equal(a.thrust_scale, b.thrust_scale)
    assert np.array_equal(a.thrust_scale[:100], c.thrust_scale)  # prefix-stable
    assert not np.array_equal(a.thrust_scale, sample_cases(vehicle, 4000, seed=8).thrust_scale)
    # 4000 samples: the standard error of the mean is std/63; 5 of them as tolerance
    assert a.thrust_scale.mean() == pytest.approx(1.0, abs=5 * 0.03 / 63)
    assert a.thrust_scale.std() == pytest.approx(0.03, rel=0.05)
    assert a.wind_speed.min() >= 0.0 and a.wind_speed.max() <= 8.0
    assert a.azimuth.mean() == pytest.approx(math.pi, rel=0.05)


def test_same_seed_same_numbers_for_chunk_sizes():
    vehicle, tables = _vehicle_and_tables()
    r50 = run_dispersion(vehicle, 200, seed=3, chunk_size=50, tables=tables)
    r1000 = run_dispersion(vehicle, 200, seed=3, chunk_size=1000, tables=tables)
    pd.testing.assert_frame_equal(r50.to_frame(), r1000.to_frame())
    assert r50.summary["statistics"] == r1000.summary["statistics"]
    frame = r50.to_frame()
    assert (frame["status"] == "impact").all()
    assert np.isfinite(frame[["apogee_m", "impact_east_m", "impact_north_m",
                              "static_margin_min_cal", "damping_ratio_min"]]).all().all()
    assert "fail_any" in frame and "fail_rail_exit_speed_min" in frame
    fail = r50.summary["requirement_failure"]
    lo, hi = fail["confidence_interval"]
    assert lo <= fail["probability"] <= hi


def test_dask_local_cluster_of_two_workers_equals_in_process():
    """A LocalCluster of two workers (threads, processes=False: starting processes on the
    shared 2-core test machine takes longer than the flights) gives the same numbers."""
    from dask.distributed import Client, LocalCluster

    vehicle, tables = _vehicle_and_tables()
    local = run_dispersion(vehicle, 120, seed=11, chunk_size=50, tables=tables)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                      dashboard_address=":0") as cluster, Client(cluster) as client:
        remote = run_dispersion(vehicle, 120, seed=11, chunk_size=50, tables=tables,
                                scheduler=client)
    pd.testing.assert_frame_equal(local.to_frame(), remote.to_frame())


def test_ellipses_of_synthetic_gaussian_points():
    rng = np.random.default_rng(0)
    n = 20000
    angle = math.radians(30.0)  # major axis 30 deg from east, i.e. bearing 60 deg
    rot = np.array([[math.cos(angle), -math.sin(angle)], [math.sin(angle), math.cos(angle)]])
    pts = rot @ (rng.standard_normal((2, n)) * np.array([[300.0], [100.0]])) + \
        np.array([[50.0], [-20.0]])
    ell = covariance_ellipses(pts[0], pts[1])
    # 20000 points: sample std within ~1 %; 3 % tolerance
    assert ell["centre"] == pytest.approx([50.0, -20.0], abs=10.0)
    assert ell["ellipses"][0]["semi_major_m"] == pytest.approx(300.0, rel=0.03)
    assert ell["ellipses"][0]["semi_minor_m"] == pytest.approx(100.0, rel=0.03)
    assert ell["ellipses"][2]["semi_major_m"] == pytest.approx(900.0, rel=0.03)
    assert ell["major_axis_bearing_deg"] == pytest.approx(60.0, abs=1.0)
    for e in ell["ellipses"]:  # bivariate normal content 1 - exp(-k^2/2)
        assert e["fraction_inside"] == pytest.approx(e["normal_fraction"], abs=0.01)


def test_clopper_pearson_interval():
    assert clopper_pearson(0, 100)[0] == 0.0
    assert clopper_pearson(0, 100)[1] == pytest.approx(0.0362, abs=2e-4)  # rule of three-ish
    lo, hi = clopper_pearson(50, 100)
    assert lo == pytest.approx(0.398, abs=2e-3) and hi == pytest.approx(0.602, abs=2e-3)


def test_sweep_grid_shape_and_margin_rises_with_span():
    vehicle = load_vehicle(VEHICLES / "model_rocket.yaml")
    span = vehicle.fins[0].span
    frame = run_sweep(vehicle, [f"fins[0].span={0.8 * span}:{1.3 * span}:3",
                                f"mass.dry_mass={vehicle.dry.mass}:{1.1 * vehicle.dry.mass}:2"])
    assert frame.shape[0] == 6
    assert {"fins[0].span", "mass.dry_mass", "static_margin_min_cal", "apogee_m",
            "damping_ratio_min", "CD0_design"} <= set(frame.columns)
    for _, group in frame.groupby("mass.dry_mass"):
        margin = group.sort_values("fins[0].span")["static_margin_min_cal"].to_numpy()
        assert np.all(np.diff(margin) > 0)


def test_sweep_quotes_the_design_mach_the_report_does():
    """The report's design Mach of a file that names none is the flight's highest Mach
    number; a sweep point at the file's own values quotes the same (not the drag-free
    estimate, M 4.96 where the sounding rocket reaches 4.65)."""
    from aerorep.results import compute_results

    vehicle = load_vehicle(VEHICLES / "model_rocket.yaml")
    frame = run_sweep(vehicle, [f"mass.dry_mass={vehicle.dry.mass}:{vehicle.dry.mass}:1"])
    results = compute_results(vehicle)
    assert results.design_mach_source == "flight"
    assert frame["design_mach"].iloc[0] == pytest.approx(results.design_mach, abs=0.011)


def test_parse_vary_with_units_and_errors():
    key, values = parse_vary("fins[0].span=80 mm:140 mm:7")
    assert key == "fins[0].span"
    assert values == pytest.approx(np.linspace(0.08, 0.14, 7))
    from aerorep.errors import InputError

    with pytest.raises(InputError, match="cannot sweep"):
        parse_vary("fins[0].spam=1:2:3")
    with pytest.raises(InputError, match="start:stop:count"):
        parse_vary("mass.dry_mass=8:11")


def test_report_section_items():
    from aerorep.report.context_types import FigureData, Row, Table
    from aerorep.report.dispersion_section import dispersion_section

    vehicle, tables = _vehicle_and_tables()
    result = run_dispersion(vehicle, 60, seed=2, tables=tables)
    items = dispersion_section(result, vehicle.requirements)
    keys = [i.key for i in items if isinstance(i, FigureData)]
    assert keys == ["dispersion_impact", "dispersion_apogee", "dispersion_margins"]
    assert all(i.svg.startswith("<svg") for i in items if isinstance(i, FigureData))
    assert any(isinstance(i, Table) and "ellipses" in i.caption for i in items)
    assert any(isinstance(i, Row) and i.label.startswith("Probability") for i in items)



def test_aerodynamic_keys_leave_the_older_keys_samples_as_they_were():
    """cn_scale and cp_shift were added after the others: each block still draws the older
    keys' uniforms first, so a seed gives the cases it gave before they existed."""
    from scipy.special import ndtri

    vehicle, _ = _vehicle_and_tables()
    cases = sample_cases(vehicle, 300, seed=11)
    child = np.random.SeedSequence(11).spawn(2)[0]
    first_eleven = np.random.Generator(np.random.PCG64(child)).random((11, 256))
    np.testing.assert_array_equal(cases.thrust_scale[:256], 1.0 + 0.03 * ndtri(first_eleven[0]))
    np.testing.assert_array_equal(cases.cd_scale[:256], 1.0 + 0.05 * ndtri(first_eleven[6]))
    # not dispersed in this file: the nominal aerodynamics
    assert np.all(cases.cn_scale == 1.0) and np.all(cases.cp_shift == 0.0)


def test_normal_force_scale_and_cp_shift_move_the_margin(tmp_path):
    import dataclasses

    from aerorep.flight.batch import BatchCases, fly_batch

    vehicle, tables = _vehicle_and_tables()
    nominal = BatchCases.nominal(vehicle, 3)
    d = vehicle.reference_diameter
    shifted = dataclasses.replace(nominal, cn_scale=np.array([1.0, 1.0, 1.2]),
                                  cp_shift=np.array([0.0, -0.5 * d, 0.0]))
    res = fly_batch(tables, shifted, descent="none")
    margin = res["static_margin_min_cal"]
    # half a calibre forward: the margin falls by about that (the flight barely changes)
    assert margin[1] == pytest.approx(margin[0] - 0.5, abs=0.02)
    # more normal force: the same neutral point, a stiffer pitch mode, less weathercocking
    assert margin[2] == pytest.approx(margin[0], abs=0.02)
    assert res["damping_ratio_min"][2] != res["damping_ratio_min"][0]
    path = tmp_path / "aero.yaml"
    path.write_text(hpr_without_dispersion() + DISPERSION
                    + "  cn_scale: {normal: [1.0, 0.1]}\n  cp_shift: {uniform: [-20 mm, 20 mm]}\n")
    (tmp_path / "motors").mkdir()
    for motor in (VEHICLES / "motors").iterdir():
        (tmp_path / "motors" / motor.name).write_bytes(motor.read_bytes())
    drawn = sample_cases(load_vehicle(path), 2000, seed=3)
    assert drawn.cn_scale.std() == pytest.approx(0.1, rel=0.1)
    assert drawn.cp_shift.min() >= -0.02 and drawn.cp_shift.max() <= 0.02


@pytest.mark.parametrize("vary, key, words", [
    # bare numbers are SI, as in the file: 80 rad is no elevation
    ("launch.elevation=80:85:2", "launch.elevation", "must be at most 90 deg"),
    ("fins[0].cant=0.5:1:2", "fins[0].cant", "must be at most 15 deg"),
    ("launch.rail_length=200:500:2", "launch.rail_length", "must be at most 100 m"),
    ("fins[0].span=10:90:2", "fins[0].span", "body diameters"),
    ("fins[0].leading_edge=1.5:3:2", "fins[0].leading_edge", "past the aft end"),
    ("mass.dry_mass=0.001:0.002:2", "mass.dry_mass", "less than the empty motor case"),
])
def test_sweep_variants_meet_the_vehicle_files_rules(vary, key, words):
    # every grid point is checked as the file is, before any flight, and the message
    # names the file, the swept key and the value
    from aerorep.errors import InputError

    vehicle = load_vehicle(VEHICLES / "hpr_k650.yaml")
    with pytest.raises(InputError) as info:
        run_sweep(vehicle, [vary])
    text = str(info.value)
    assert "hpr_k650.yaml" in text and f"{key}: " in text and words in text


def test_sweep_of_two_keys_keeps_both_and_python_changes():
    import dataclasses

    from aerorep.studies.sweep import apply_values

    vehicle = load_vehicle(VEHICLES / "model_rocket.yaml")
    # a change made in Python after loading stays in every variant
    changed = dataclasses.replace(vehicle, launch=dataclasses.replace(vehicle.launch,
                                                                      elevation=1.3))
    v = apply_values(changed, {"fins[0].span": 0.05, "mass.dry_mass": 0.05})
    assert v.fins[0].span == 0.05 and v.dry.mass == 0.05 and v.launch.elevation == 1.3
    # a derived value follows: fins moved onto the nose get the nose's radius at the root
    fin = vehicle.fins[0]
    moved = apply_values(vehicle, {"fins[0].leading_edge": 0.02})
    expected = float(vehicle.body.radius_at(0.02 + 0.5 * fin.root_chord))
    assert expected < fin.body_radius
    assert moved.fins[0].body_radius == pytest.approx(expected)


def test_a_diverged_case_fails_the_requirements():
    # it has no figures (NaN) to judge, which alone would read as "not evaluated"
    import pandas as pd

    from aerorep.studies.dispersion import _add_failures

    vehicle = load_vehicle(VEHICLES / "hpr_k650.yaml")
    columns = {"status": ["apogee", "diverged", "never_left_rail"]}
    frame = pd.DataFrame(columns)
    for name in ("static_margin_min_judged_cal", "static_margin_max_judged_cal",
                 "rail_exit_speed_m_s", "damping_ratio_min_judged", "static_margin_min_cal",
                 "static_margin_max_cal", "damping_ratio_min", "max_dynamic_pressure_pa",
                 "max_q_alpha_pa_rad"):
        frame[name] = [3.0 if "margin" in name else 30.0 if "speed" in name else 0.2
                       if "damping" in name else 1.0, np.nan, np.nan]
    _add_failures(vehicle, frame)
    assert frame["fail_any"].tolist() == [False, True, True]
