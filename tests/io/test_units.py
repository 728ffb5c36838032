"""Tests of :func:`aerorep.io.units.to_si`: unit strings to SI floats, and refusals."""

from __future__ import annotations

import math

import pytest

from aerorep.errors import InputError
from aerorep.io.units import KINDS, is_unitless_number, to_si

# (value, kind, SI result)
GOOD = [
    ("4.3 in", "length", 4.3 * 0.0254),
    ("110 mm", "length", 0.110),
    ("20 um", "length", 20e-6),
    ("20 µm", "length", 20e-6),
    ("2 ft", "length", 0.6096),
    ("1.5 km", "length", 1500.0),
    ("450 g", "mass", 0.450),
    ("3.2 kg", "mass", 3.2),
    ("1 lb", "mass", 0.45359237),
    ("4 s", "time", 4.0),
    ("250 ms", "time", 0.25),
    ("450 lbf", "force", 450 * 4.4482216152605),
    ("2 kN", "force", 2000.0),
    ("2000 N", "force", 2000.0),
    ("10 deg", "angle", math.radians(10)),
    ("0.17 rad", "angle", 0.17),
    ("90 degree", "angle", math.pi / 2),
    ("30 arcminute", "angle", math.radians(0.5)),
    ("100 grad", "angle", math.pi / 2),  # the gradian, whatever pint calls it
    ("50 gon", "angle", math.pi / 4),
    ("4.2 kg m^2", "inertia", 4.2),
    ("4.2 kg*m**2", "inertia", 4.2),
    ("120 kg cm^2", "inertia", 0.012),
    ("50 kPa", "pressure", 50e3),
    ("1 bar", "pressure", 1e5),
    ("1 kg/(m s^2)", "pressure", 1.0),
    ("10 knot", "speed", 10 * 1852 / 3600),
    ("5 m/s", "speed", 5.0),
    ("36 km/h", "speed", 10.0),
    ("0.05", "number", 0.05),
    ("5 percent", "number", 0.05),
    # bare numbers (and numbers written as strings) are SI
    (0.4, "length", 0.4),
    (7, "mass", 7.0),
    (-2, "length", -2.0),
    ("0.4", "length", 0.4),
    (" -3e-2 ", "length", -0.03),
    (1.5, "angle", 1.5),
    ("85", "angle", 85.0),
]


@pytest.mark.parametrize("value, kind, expected", GOOD, ids=[f"{v!r}-{k}" for v, k, _ in GOOD])
def test_conversions(value, kind, expected):
    result = to_si(value, kind)
    assert isinstance(result, float)
    assert result == pytest.approx(expected, rel=1e-9)


# (value, kind, words in the message)
BAD = [
    ("3 kg", "length", "'3 kg' is not a length"),
    ("2 m", "mass", "is not a mass"),
    ("1 m**2", "inertia", "is not an inertia"),
    ("5 N", "pressure", "is not a pressure"),
    ("4 m", "speed", "is not a speed"),
    ("10 m", "angle", "is not an angle"),
    ("5 percent", "angle", "is not an angle"),
    ("3 deg", "number", "has units, but this is a plain number"),
    ("2 m", "number", "plain number"),
    ("10 blorps", "length", "cannot read '10 blorps'"),
    ("ten metres", "length", "cannot read"),
    ("", "length", "cannot read"),
    ("(1 m", "length", "cannot read"),
    ("20 degC", "length", "cannot read"),
    (True, "length", "got the boolean True"),
    (False, "angle", "got the boolean False"),
    (None, "mass", "got nothing"),
    ([1, 2], "length", "got a list"),
    ({"value": 1}, "length", "got a mapping"),
    (float("inf"), "length", "must be finite"),
    (float("-inf"), "force", "must be finite"),
    (float("nan"), "mass", "must be finite"),
    ("inf m", "length", "must be finite"),
    ("nan kg", "mass", "must be finite"),
    ("1e999 m", "length", "must be finite, got '1e999 m'"),
    ("1e999", "length", "must be finite"),
    ("1" * 101 + " m", "length", "too long to be a quantity"),
    ("m" * 5000, "length", "5000 characters, too long"),
    (10**400, "length", "too large"),
    ("9**9**9 m", "length", "powers are allowed only on units"),
    ("10**400 m", "length", "powers are allowed only on units"),
    ("(m**2)**99", "inertia", "powers are allowed only on units"),
    ("m^2^99", "inertia", "powers are allowed only on units"),
    ("1 m^100", "length", "powers are allowed only on units"),
]


@pytest.mark.parametrize("value, kind, words", BAD, ids=[f"{v!r:.30}-{k}" for v, k, _ in BAD])
def test_refusals(value, kind, words):
    with pytest.raises(InputError) as info:
        to_si(value, kind, file="rocket.yaml", key="fins[0].span", line=12)
    message = str(info.value)
    assert message.startswith("rocket.yaml:12: fins[0].span: "), message
    assert words in message
    assert "(expected " in message
    assert len(message) < 400


def test_expected_text_names_the_kind():
    with pytest.raises(InputError) as info:
        to_si("3 kg", "length")
    assert info.value.expected == KINDS["length"][2]


def test_no_location_when_none_given():
    with pytest.raises(InputError) as info:
        to_si("3 kg", "length")
    assert str(info.value).startswith("'3 kg' is not a length")


def test_unknown_kind_is_a_programming_error():
    with pytest.raises(ValueError, match="unknown kind"):
        to_si(1.0, "temperature")


def test_every_kind_takes_a_bare_number():
    for kind in KINDS:
        assert to_si(2, kind) == 2.0


@pytest.mark.parametrize("value, expected", [
    (85, True), (0.5, True), ("85", True), (" 1e-3 ", True), ("85 deg", False),
    (True, False), (None, False), ("", False), ("1" * 200, False)])
def test_is_unitless_number(value, expected):
    assert is_unitless_number(value) is expected


@pytest.mark.parametrize("text", ["6,2 kg", "0,1 m", "1,2,3 m", "1,000 N"])
def test_decimal_commas_are_refused_not_misread(text):
    """pint reads ',' as a thousands separator ('6,2 kg' -> 62 kg): refuse instead."""
    kind = {"kg": "mass", "m": "length", "N": "force"}[text.split()[-1]]
    with pytest.raises(InputError, match="comma"):
        to_si(text, kind, key="mass.dry_mass")
