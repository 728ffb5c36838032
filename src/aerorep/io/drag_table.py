"""Reader of a drag table (Mach, C_D), the vehicle file's ``drag: {table: ...}``."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from aerorep.errors import InputError
from aerorep.io.yaml_source import MAX_FILE_BYTES


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def read_drag_table(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """Read a drag table: two columns Mach, C_D, comma or white-space separated.

    One header line of text (its first field not a number) is skipped; ``#``
    starts a comment; any other field that is not a number is an error naming
    it and its line. Mach must rise strictly from >= 0 and C_D be positive and
    finite.
    """
    path = Path(path)
    try:
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            raise InputError(f"is {size} bytes, too large for a drag table", file=path,
                             expected=f"a table under {MAX_FILE_BYTES} bytes")
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise InputError("is not UTF-8 text", file=path) from None
    except OSError as exc:
        raise InputError(f"cannot read the drag table ({exc.strerror or exc})", file=path,
                         expected="a Mach, CD table file") from None
    rows = []
    header = False
    for number, line in enumerate(text.splitlines(), start=1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        fields = [f for f in line.replace(",", " ").replace(";", " ").split() if f]
        try:
            values = [float(f) for f in fields]
        except ValueError:
            if not rows and not header and not _is_number(fields[0]):
                header = True
                continue  # a header line: it does not start with a number
            bad = next(f for f in fields if not _is_number(f))
            raise InputError(f"{bad[:30]!r} is not a number (line {line[:60]!r})", file=path,
                             line=number, expected="two numbers, Mach and CD") from None
        if len(values) < 2:
            raise InputError("line has fewer than two numbers", file=path, line=number,
                             expected="Mach, CD")
        mach, cd = values[0], values[1]
        if not (math.isfinite(mach) and math.isfinite(cd)) or mach < 0 or cd <= 0:
            raise InputError(f"Mach {mach:g}, CD {cd:g} is not a valid point", file=path,
                             line=number, expected="Mach >= 0 and CD > 0")
        if rows and mach <= rows[-1][0]:
            raise InputError(f"Mach {mach:g} does not rise from the line before", file=path,
                             line=number, expected="Mach increasing down the table")
        rows.append((mach, cd))
    if len(rows) < 2:
        raise InputError("has fewer than two points", file=path, expected="Mach, CD rows")
    array = np.array(rows)
    return array[:, 0], array[:, 1]
