"""Reader of RASP ``.eng`` motor files.

The format (RASP, as written by thrustcurve.org and read by OpenRocket's
``RASPMotorLoader``)::

    ; comment lines start with ';' (a ';' later in a line starts a comment too)
    L995-RL 75 486 0 1.996 3.591 CTI
    0.02 50
    ...
    3.8 0

The header holds 7 whitespace-separated fields: name, diameter [mm], length
[mm], delays (``0``, ``P``, ``5-10-15``...), propellant mass [kg], total
loaded mass [kg], manufacturer. Then come ``time thrust`` pairs [s, N] until
the next header or the end of the file; a file may hold several motors. Inside
a motor's data, a line of 7 fields starts the next motor.

Every problem raises :class:`~aerorep.errors.MotorFileError` naming the file,
the 1-based line and what was expected.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

from aerorep.errors import InputError, MotorFileError
from aerorep.vehicle.motor import Motor

__all__ = ["read_eng", "parse_eng", "MAX_FILE_BYTES", "MAX_POINTS"]

#: Largest .eng file read [bytes]; real ones are a few kB to ~100 kB.
MAX_FILE_BYTES = 10 * 1024 * 1024
#: Most thrust-curve points read from one file (all motors); real curves have 10 to a
#: few thousand (test-stand data), and a million would take tens of seconds.
MAX_POINTS = 100_000

_HEADER_FIELDS = 7
_HEADER_EXPECTED = (
    "a header 'name diameter_mm length_mm delays propellant_kg total_kg manufacturer', "
    "e.g. 'L995-RL 75 486 0 1.996 3.591 CTI'"
)
_DATA_EXPECTED = "a data line 'time_s thrust_N' (2 numbers) or a 7-field motor header"


@dataclass
class _Block:
    line: int
    fields: list[str]
    points: list[tuple[float, float]] = field(default_factory=list)


def read_eng(path: str | Path, *, designation: str | None = None) -> Motor:
    """Read a motor from a RASP ``.eng`` file.

    Parameters
    ----------
    path : str or Path
        The ``.eng`` file, read as UTF-8 (Latin-1 if it is not valid UTF-8).
    designation : str, optional
        Which motor to take from a file holding several; the first by default.

    Returns
    -------
    Motor
        SI units (diameter and length converted from mm to m); ``source`` is
        the path.

    Raises
    ------
    MotorFileError
        If the file is missing, too large, or malformed.
    """
    name = str(path)
    data = read_motor_file_bytes(path, "a RASP .eng file", MAX_FILE_BYTES)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        text = data.decode("latin-1")
    return parse_eng(text, source=name, designation=designation)


def parse_eng(text: str, *, source: str = "<string>", designation: str | None = None) -> Motor:
    """Parse the text of a RASP ``.eng`` file.

    Parameters
    ----------
    text : str
        File contents.
    source : str
        Name used in error messages and stored as ``Motor.source``.
    designation : str, optional
        Which motor to take; the first by default.

    Returns
    -------
    Motor

    Raises
    ------
    MotorFileError
        On any problem with the text (line numbers are 1-based).
    """
    blocks = _split_blocks(text.removeprefix("\ufeff"), source)  # byte-order mark
    for block in blocks:
        _check_points(block, source)
    if designation is None:
        chosen = blocks[0]
    else:
        matches = [b for b in blocks if b.fields[0] == designation]
        if not matches:
            available = ", ".join(repr(b.fields[0]) for b in blocks)
            raise MotorFileError(
                f"no motor named {designation!r} in the file",
                file=source, expected=f"one of {available}",
            )
        chosen = matches[0]
    return _build_motor(chosen, source)


def _split_blocks(text: str, source: str) -> list[_Block]:
    blocks: list[_Block] = []
    seen_content = False
    points = 0
    for number, raw in enumerate(re.split(r"\r\n|\r|\n", text), start=1):
        if raw.strip():
            seen_content = True
        tokens = raw.split(";", 1)[0].split()
        if not tokens:
            continue
        if not blocks or len(tokens) == _HEADER_FIELDS:
            blocks.append(_parse_header(tokens, number, source, first=not blocks))
        else:
            block = blocks[-1]
            time, thrust = _parse_point(tokens, number, source)
            if block.points and time <= block.points[-1][0]:
                raise MotorFileError(
                    f"time not increasing in motor {block.fields[0]!r}: "
                    f"{time:g} s after {block.points[-1][0]:g} s",
                    file=source, line=number, expected="strictly increasing times",
                )
            block.points.append((time, thrust))
            points += 1
            if points > MAX_POINTS:
                raise MotorFileError(f"more than {MAX_POINTS} thrust-curve points; refusing "
                                     "the file", file=source, line=number,
                                     expected=f"at most {MAX_POINTS} 'time thrust' lines")
    if not blocks:
        if not seen_content:
            raise MotorFileError("empty motor file", file=source, expected=_HEADER_EXPECTED)
        raise MotorFileError("no motor header found (only comments)", file=source,
                             expected=_HEADER_EXPECTED)
    return blocks


def _number(token: str, what: str, line: int, source: str, expected: str) -> float:
    try:
        value = float(token)
    except ValueError:
        raise MotorFileError(f"{what} {token!r} is not a number", file=source, line=line,
                             expected=expected) from None
    if not math.isfinite(value):
        raise MotorFileError(f"{what} {token!r} is not finite", file=source, line=line,
                             expected=expected)
    return value


def _parse_header(tokens: list[str], line: int, source: str, *, first: bool) -> _Block:
    if len(tokens) != _HEADER_FIELDS:
        problem = f"motor header has {len(tokens)} fields, not {_HEADER_FIELDS}"
        if first and len(tokens) == 2:
            problem = "data line before any motor header (no header)"
        raise MotorFileError(problem, file=source, line=line, expected=_HEADER_EXPECTED)
    checks = ((1, "diameter", "mm"), (2, "length", "mm"),
              (4, "propellant mass", "kg"), (5, "total mass", "kg"))
    values = {}
    for index, what, unit in checks:
        value = _number(tokens[index], f"header field {index + 1} ({what})", line, source,
                        _HEADER_EXPECTED)
        if value <= 0.0:
            raise MotorFileError(f"{what} must be positive, got {value:g} {unit}",
                                 file=source, line=line, expected=f"a {what} > 0 [{unit}]")
        values[what] = value
    if values["propellant mass"] > values["total mass"]:
        raise MotorFileError(
            f"propellant mass {values['propellant mass']:g} kg exceeds total mass "
            f"{values['total mass']:g} kg",
            file=source, line=line, expected="propellant mass <= total (loaded) mass",
        )
    return _Block(line=line, fields=tokens)


def _parse_point(tokens: list[str], line: int, source: str) -> tuple[float, float]:
    if len(tokens) != 2:
        plural = "" if len(tokens) == 1 else "s"
        raise MotorFileError(f"data line has {len(tokens)} field{plural}, not 2",
                             file=source, line=line, expected=_DATA_EXPECTED)
    time = _number(tokens[0], "time", line, source, "a time in seconds")
    thrust = _number(tokens[1], "thrust", line, source, "a thrust in newtons")
    if time < 0.0:
        raise MotorFileError(f"negative time {time:g} s", file=source, line=line,
                             expected="times >= 0 s from ignition")
    if thrust < 0.0:
        raise MotorFileError(f"negative thrust {thrust:g} N", file=source, line=line,
                             expected="thrust >= 0 N")
    return time, thrust


def _check_points(block: _Block, source: str) -> None:
    name = block.fields[0]
    if len(block.points) < 2:
        raise MotorFileError(
            f"motor {name!r} has {len(block.points)} data point(s), too few for a thrust curve",
            file=source, line=block.line,
            expected="at least 2 'time thrust' lines after the header",
        )
    impulse, last_t, last_f = 0.0, 0.0, 0.0  # RASP: the curve starts from (0, 0)
    for time, thrust in block.points:
        impulse += 0.5 * (thrust + last_f) * (time - last_t)
        last_t, last_f = time, thrust
    if not math.isfinite(impulse):
        raise MotorFileError(f"motor {name!r}: total impulse overflows (not finite)",
                             file=source, line=block.line, expected="a realistic thrust curve")
    if impulse <= 0.0:
        raise MotorFileError(f"motor {name!r} has zero total impulse (all thrust is 0)",
                             file=source, line=block.line, expected="some thrust > 0 N")


def _build_motor(block: _Block, source: str) -> Motor:
    f = block.fields
    times = [p[0] for p in block.points]
    thrusts = [p[1] for p in block.points]
    try:
        return Motor(
            designation=f[0],
            time=times,
            thrust=thrusts,
            propellant_mass=float(f[4]),
            total_mass=float(f[5]),
            diameter=float(f[1]) / 1000.0,
            length=float(f[2]) / 1000.0,
            manufacturer=f[6],
            delays=f[3],
            source=source,
        )
    except InputError as exc:  # e.g. an impulse that overflows to inf
        raise MotorFileError(exc.problem, file=source, line=block.line,
                             expected=exc.expected) from None


def read_motor_file_bytes(path, kind: str, max_bytes: int) -> bytes:
    """The bytes of a motor file, or a MotorFileError naming it: missing, a folder,
    unreadable or over ``max_bytes``. ``kind`` names the format, e.g. "a RASP .eng file"."""
    path = Path(path)
    name = str(path)
    try:
        if path.is_dir():
            raise MotorFileError("is a directory, not a motor file", file=name, expected=kind)
        size = path.stat().st_size
        if not path.is_file():  # a device or fifo: its size says nothing of what it yields
            raise MotorFileError("is not a regular file (a device or fifo)", file=name,
                                 expected=kind)
    except FileNotFoundError:
        raise MotorFileError("motor file not found", file=name,
                             expected=f"the path of an existing {kind.removeprefix('a ')}") from None
    except OSError as exc:
        raise MotorFileError(f"cannot access the motor file ({exc.strerror or exc})",
                             file=name) from None
    if size > max_bytes:
        raise MotorFileError(f"file too large ({size} bytes); refusing to read it", file=name,
                             expected=f"{kind} under {max_bytes} bytes")
    try:
        with path.open("rb") as handle:  # at most one byte more than allowed
            data = handle.read(max_bytes + 1)
    except OSError as exc:
        raise MotorFileError(f"cannot read the motor file ({exc.strerror or exc})",
                             file=name) from None
    if len(data) > max_bytes:  # it grew since its size was read
        raise MotorFileError(f"file too large (over {max_bytes} bytes); refusing to read it",
                             file=name, expected=f"{kind} under {max_bytes} bytes")
    return data
