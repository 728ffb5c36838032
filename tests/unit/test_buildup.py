"""The build-up's closed forms and invariances (issue 3's 'Closed forms')."""

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

import aerorep
from aerorep.aero.buildup import build_coefficients
from aerorep.errors import InputError


def vehicle_file(tmp_path, k=1.0, span=0.10, fins=True, shape="tangent_ogive", name="v.yaml"):
    """A nose-tube vehicle with every length scaled by k (and the inertias by k², as a
    scaled vehicle's are; the coefficients do not depend on them)."""
    data = {
        "name": "scaled",
        "body": [{"nose": {"shape": shape, "length": 0.4 * k, "diameter": 0.1 * k}},
                 {"tube": {"length": 1.6 * k, "diameter": 0.1 * k}}],
        "mass": {"dry_mass": 5.0, "dry_cg": 1.1 * k, "dry_pitch_inertia": 2.0 * k**2,
                 "dry_roll_inertia": 0.01 * k**2},
        "motor": {"thrust": 500.0, "burn_time": 2.0, "propellant_mass": 0.5,
                  "propellant_cg": 1.8 * k},
        "launch": {"rail_length": 3.0},
    }
    if shape == "power":
        data["body"][0]["nose"]["parameter"] = 0.5
    if fins:
        data["fins"] = [{"count": 4, "root_chord": 0.2 * k, "tip_chord": 0.08 * k,
                         "span": span * k, "sweep": 0.1 * k, "thickness": 0.004 * k,
                         "leading_edge": 1.78 * k}]
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data))
    return aerorep.load_vehicle(path)


@pytest.mark.parametrize("shape", ["conical", "tangent_ogive", "elliptical", "haack", "power"])
@pytest.mark.parametrize("method_set", ["aerorep", "openrocket"])
def test_body_alone_normal_force_slope_is_two(tmp_path, shape, method_set):
    """(14.2-4): a nose-cylinder whose base is the reference area has C_N_alpha = 2 at low speed
    (the cross-flow term has zero slope)."""
    vehicle = vehicle_file(tmp_path, fins=False, shape=shape)
    table = build_coefficients(vehicle, [0.1], method_set=method_set)
    assert table.slopes()["CN_alpha"].iloc[0] == pytest.approx(2.0, rel=1e-9)


@pytest.mark.parametrize("method_set", ["aerorep", "openrocket"])
def test_vanishing_fin_adds_nothing(tmp_path, method_set):
    bare = build_coefficients(vehicle_file(tmp_path, fins=False), [0.3, 2.0],
                              method_set=method_set).slopes()
    # the vehicle file refuses spans below 10 um; the model itself takes any span
    import dataclasses

    small = vehicle_file(tmp_path, name="t.yaml")
    tiny_vehicle = dataclasses.replace(small, fins=tuple(dataclasses.replace(f, span=1e-7)
                                                         for f in small.fins))
    tiny = build_coefficients(tiny_vehicle, [0.3, 2.0], method_set=method_set).slopes()
    assert tiny["CN_alpha"].to_numpy() == pytest.approx(bare["CN_alpha"].to_numpy(), abs=1e-5)


def test_totals_are_sums_of_components(tmp_path):
    table = build_coefficients(vehicle_file(tmp_path), [0.5, 1.5, 3.0], np.radians([0, 5, 10]))
    frame = table.frame
    names = [c.name for c in table.components]
    assert frame["CN"].to_numpy() == pytest.approx(
        sum(frame[f"CN_{n}"] for n in names).to_numpy(), rel=1e-12)
    assert frame["CN_alpha"].to_numpy() == pytest.approx(
        sum(frame[f"CN_alpha_{n}"] for n in names).to_numpy(), rel=1e-12)
    # (14.3-2): Cm_alpha = CN_alpha (x_ref - x_np)/d
    assert frame["Cm_alpha"].to_numpy() == pytest.approx(
        (frame["CN_alpha"] * (table.x_ref - frame["x_np"]) / table.reference_length).to_numpy())


def test_coefficients_continuous_in_mach(tmp_path):
    table = build_coefficients(vehicle_file(tmp_path), np.linspace(0.0, 6.0, 1201))
    cna = table.slopes()["CN_alpha"].to_numpy()
    assert np.all(np.isfinite(cna))
    assert np.max(np.abs(np.diff(cna))) < 0.05 * np.max(cna)  # no jump at any Mach


def test_bad_grid_is_refused(tmp_path):
    vehicle = vehicle_file(tmp_path)
    with pytest.raises(InputError):
        build_coefficients(vehicle, [7.0])
    with pytest.raises(InputError):
        build_coefficients(vehicle, [0.5], [np.radians(45)])
    with pytest.raises(InputError):
        build_coefficients(vehicle, [0.5], method_set="datcom")


@settings(max_examples=15, deadline=None)
@given(k=st.floats(0.2, 20.0), mach=st.floats(0.05, 5.5), alpha_deg=st.floats(1.0, 15.0))
def test_scaling_all_lengths_scales_cp_and_keeps_coefficients(tmp_path_factory, k, mach,
                                                              alpha_deg):
    tmp = tmp_path_factory.mktemp("scale")
    base = build_coefficients(vehicle_file(tmp, 1.0, name="a.yaml"), [mach],
                              [np.radians(alpha_deg)], x_ref=1.1).frame.iloc[-1]
    scaled = build_coefficients(vehicle_file(tmp, k, name="b.yaml"), [mach],
                                [np.radians(alpha_deg)], x_ref=1.1 * k).frame.iloc[-1]
    for key in ("CN", "CN_alpha", "Cm", "Cm_alpha", "Cm_q", "CN_q", "Cl_p", "Cl_delta"):
        assert scaled[key] == pytest.approx(base[key], rel=1e-7, abs=1e-9), key
    for key in ("x_cp", "x_np"):
        assert scaled[key] == pytest.approx(k * base[key], rel=1e-7), key


def test_carryover_strip_ends_where_a_boattail_starts_under_the_fins(tmp_path):
    """Fins whose aft root lies over a boattail: the planar carry-over strip ends where the
    body narrows (NACA 1307 eq. (70) clipped at that station), so K_B(W) is smaller than over
    a full tube faster than sound; subsonically it is eq. (21) either way."""
    plain = vehicle_file(tmp_path)  # root trailing edge 1.98 m, tube to 2.0 m
    data = yaml.safe_load((tmp_path / "v.yaml").read_text())
    data["body"][1]["tube"]["length"] = 1.5  # tube ends at 1.9 m, under the root
    data["body"].append({"transition": {"length": 0.1, "aft_diameter": 0.08}})
    (tmp_path / "bt.yaml").write_text(yaml.safe_dump(data))
    boattail = aerorep.load_vehicle(tmp_path / "bt.yaml")
    mach = [0.5, 0.9, 2.0, 3.0]
    k_plain = build_coefficients(plain, mach).slopes()["K_BW_0"].to_numpy()
    k_bt = build_coefficients(boattail, mach).slopes()["K_BW_0"].to_numpy()
    assert k_bt[:2] == pytest.approx(k_plain[:2], rel=1e-12)
    assert np.all(k_bt[2:] < k_plain[2:])
    assert np.all(k_bt[2:] > 0)


def test_cl_cant_sums_each_fin_set_at_its_own_cant(tmp_path):
    """Two fin sets, one canted: Cl_cant is that set's C_l_delta times its cant (the
    forcing of the roll), where Cl_delta, per radian of a common cant, holds both sets."""
    import dataclasses
    import math

    vehicle = vehicle_file(tmp_path)
    fin = vehicle.fins[0]
    canards = dataclasses.replace(fin, leading_edge=0.6, cant=0.0)
    canted = dataclasses.replace(fin, cant=math.radians(0.5))
    both = dataclasses.replace(vehicle, fins=(canards, canted))
    alone = dataclasses.replace(vehicle, fins=(canted,))
    mach = [0.3, 2.0]
    s_both = build_coefficients(both, mach, [0.0]).slopes()
    s_alone = build_coefficients(alone, mach, [0.0]).slopes()
    np.testing.assert_allclose(s_both["Cl_cant"], s_alone["Cl_delta"] * math.radians(0.5),
                               rtol=1e-12)
    assert np.all(s_both["Cl_delta"] > 1.5 * s_alone["Cl_delta"])
