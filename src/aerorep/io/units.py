"""Unit strings at the input edge: ``"24 in"``, ``"3.2 kg"``, ``"10 deg"`` -> SI floats.

This is the only place where units are parsed (with pint). Everything past the
readers works in SI floats and radians.
"""

from __future__ import annotations

import math
import re
from functools import lru_cache

from aerorep.errors import InputError

#: Physical kinds a vehicle-file value can have: pint dimensionality, SI unit
#: shown in messages, and an example used in "expected ..." hints.
KINDS: dict[str, tuple[str, str, str]] = {
    "length": ("[length]", "m", "a length such as 0.11 m, 110 mm or 4.3 in"),
    "mass": ("[mass]", "kg", "a mass such as 3.2 kg or 450 g"),
    "time": ("[time]", "s", "a time such as 4 s"),
    "force": ("[mass] * [length] / [time] ** 2", "N", "a force such as 2000 N or 450 lbf"),
    "speed": ("[length] / [time]", "m/s", "a speed such as 5 m/s or 10 knot"),
    "inertia": ("[mass] * [length] ** 2", "kg m^2", "a moment of inertia such as 4.2 kg m^2"),
    "pressure": ("[mass] / [length] / [time] ** 2", "Pa", "a pressure such as 50 kPa"),
    "area": ("[length] ** 2", "m^2", "an area such as 0.8 m^2"),
    "angle": ("", "rad", "an angle such as 10 deg or 0.17 rad"),
    "number": ("", "", "a plain number"),
}

#: pint names the gradian (grad, gon) "grade" in some versions, "gradian" in others.
_ANGLE_UNITS = {"radian", "degree", "arcminute", "arcsecond", "turn", "gradian", "grade",
                "milliradian"}

#: Longest string read as a quantity [characters].
MAX_QUANTITY_CHARS = 100
#: A power operator in a quantity string.
_POWER = re.compile(r"\*\*|\^")
#: An accepted power: a unit name raised to a small literal exponent, not raised again
#: ("kg m^2", "m**-1"). pint evaluates powers exactly, so "9**9**9 m" would never end.
_SAFE_POWER = re.compile(r"(?<=[^\W\d])\s*(?:\*\*|\^)\s*\(?\s*[+-]?\d{1,2}(?:\.\d{1,3})?\s*\)?"
                         r"(?!\s*(?:\*\*|\^|\d|\.))")
#: A bare number written as a string ("0.4", "-3e-2"): SI, like a bare number.
_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")


@lru_cache(maxsize=1)
def _registry():
    # Not pint's cache_folder=":auto:" (0.3 s faster): its cache files are written in place,
    # so concurrent builds can leave a spliced or truncated file behind.
    import pint

    return pint.UnitRegistry()


def _is_number(value: object) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def is_unitless_number(value: object) -> bool:
    """True for a bare number, or a string holding only a number (``"85"``)."""
    if _is_number(value):
        return True
    return isinstance(value, str) and len(value) <= MAX_QUANTITY_CHARS \
        and _NUMBER.fullmatch(value.strip()) is not None


def _shown(value: object) -> str:
    """A short description of a value that is not a number or a string."""
    if value is None:
        return "nothing"
    if isinstance(value, bool):
        return f"the boolean {value}"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, (list, tuple, set)):
        return "a list"
    text = f"{type(value).__name__} {value!r}"
    return text if len(text) <= 80 else text[:77] + "..."


def _float(value, example: str, where: dict) -> float:
    try:
        return float(value)
    except OverflowError:
        raise InputError("is a number too large to use", expected=example, **where) from None


def to_si(value: object, kind: str, *, file=None, key=None, line=None) -> float:
    """Convert a vehicle-file value to an SI float.

    Parameters
    ----------
    value : int, float or str
        A bare number (taken as SI: m, kg, s, N, rad) or a string with a unit
        (``"24 in"``, ``"10 deg"``, ``"4.2 kg m^2"``).
    kind : str
        One of :data:`KINDS`.
    file, key, line
        Where the value came from, for the error message.

    Returns
    -------
    float
        The value in SI units (radians for angles).

    Raises
    ------
    InputError
        The value is not a number or a quantity of the right kind, or not finite.
    """
    if kind not in KINDS:
        raise ValueError(f"unknown kind {kind!r}; known: {', '.join(KINDS)}")
    dimensionality, si_unit, example = KINDS[kind]
    where = {"file": file, "key": key, "line": line}
    if _is_number(value):
        result = _float(value, example, where)
    elif isinstance(value, str):
        result = _parse_string(value, kind, where)
    else:
        raise InputError(f"must be a number or a quantity, got {_shown(value)}",
                         expected=example, **where)
    if not math.isfinite(result):
        shown = repr(value) if isinstance(value, str) else f"{result!r}"
        raise InputError(f"must be finite, got {shown}", expected=example, **where)
    return result


def _parse_string(text: str, kind: str, where: dict) -> float:
    dimensionality, si_unit, example = KINDS[kind]
    if len(text) > MAX_QUANTITY_CHARS:
        raise InputError(f"is a string of {len(text)} characters, too long to be a quantity",
                         expected=example, **where)
    text = text.strip()
    if "," in text:  # pint reads "6,2 kg" as 62 kg (thousands separator): refuse, never guess
        raise InputError(f"{text!r} has a comma; write the decimal point as '.' and no "
                         "thousands separators", expected=example, **where)
    if _NUMBER.fullmatch(text):  # a bare number written as a string: SI, like a bare number
        return _float(text, example, where)
    if len(_POWER.findall(text)) != len(_SAFE_POWER.findall(text)):
        raise InputError(f"cannot read {text!r} as a quantity (powers are allowed only on units, "
                         "with a small whole exponent)", expected=example, **where)
    ureg = _registry()
    try:
        quantity = ureg.Quantity(text)
    except Exception as exc:  # pint raises many types for unparseable text
        why = {"UndefinedUnitError": "an unknown unit",
               "OffsetUnitCalculusError": "a temperature offset unit cannot be multiplied",
               "DimensionalityError": "units that do not combine"}.get(
                   type(exc).__name__, "not a number with a unit")
        raise InputError(f"cannot read {text!r} as a quantity ({why})",
                         expected=example, **where) from None
    if not isinstance(quantity, ureg.Quantity):  # a bare number in a string
        return _float(quantity, example, where)
    units = {str(name) for name, _power in quantity.unit_items()}
    if not units:  # a bare number pint read ("nan", "inf", "2*3"): SI, like a bare number
        return _float(quantity.magnitude, example, where)
    if kind == "angle":
        if quantity.dimensionless and (units <= _ANGLE_UNITS):
            return _float(quantity.to("radian").magnitude, example, where)
        raise InputError(f"{text!r} is not an angle", expected=example, **where)
    if kind == "number":
        if quantity.dimensionless and not (units & _ANGLE_UNITS):
            return _float(quantity.to("dimensionless").magnitude, example, where)
        raise InputError(f"{text!r} has units, but this is a plain number", expected=example, **where)
    target = ureg.Unit(si_unit.replace("^", "**"))
    if quantity.dimensionality != target.dimensionality:
        article = "an" if kind[0] in "aeiou" else "a"
        raise InputError(f"{text!r} is not {article} {kind} (its units are {quantity.units:~})",
                         expected=example, **where)
    return _float(quantity.to(target).magnitude, example, where)
