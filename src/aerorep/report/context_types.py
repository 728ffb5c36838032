"""Plain data the templates lay out: rows, tables, figures, and number formatting."""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True, slots=True)
class Row:
    """One table row: a quantity, its value as text, its unit, and a note."""

    label: str
    value: str
    unit: str = ""
    note: str = ""


@dataclass(frozen=True, slots=True)
class Table:
    caption: str
    header: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]


@dataclass(frozen=True, slots=True)
class FigureData:
    key: str
    caption: str
    svg: str


@dataclass(frozen=True, slots=True)
class Section:
    """A numbered section of the report: anchor id, title and its items in order."""

    id: str
    title: str
    items: list


_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def fmt(value: float | None, digits: int = 4, *, zero_below: float = 0.0) -> str:
    """A number with ``digits`` significant figures; an em dash for None.

    ``zero_below``: magnitudes under it print as 0 (integration round-off in a
    quantity that is zero, such as the downrange of a vertical flight in still air).
    """
    if value is None:
        return "—"
    if not math.isfinite(value):
        return "not finite"
    if value == 0 or abs(value) < zero_below:
        return "0"
    text = f"{value:.{digits}g}"
    if "e" in text and 0 <= int(text.split("e")[1]) < 6:
        # up to a million: plain digits, rounded to the significant figures
        return f"{round(value, digits - 1 - int(text.split('e')[1])):.0f}"
    if "e" in text:
        mantissa, exponent = text.split("e")
        return f"{mantissa}×10{str(int(exponent)).translate(_SUPERSCRIPT)}"
    return text
