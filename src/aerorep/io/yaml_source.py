"""Reading a YAML file with the line of every key, and checking values where they are read.

The machinery under :mod:`aerorep.io.vehicle_yaml`: :func:`read_yaml` parses
safely (size limit, no alias expansion, duplicate keys refused) and maps every
key path to its line; :class:`Reader` checks one value at a time and raises
:class:`~aerorep.errors.InputError` with file, line, key path and expectation.
"""

from __future__ import annotations

import difflib
import hashlib
import math
from pathlib import Path
from typing import Any

import yaml

from aerorep.errors import InputError
from aerorep.io.units import KINDS, is_unitless_number, to_si

#: Refuse vehicle files larger than this before parsing them [bytes].
MAX_FILE_BYTES = 1_000_000
#: Most YAML nodes (keys, values, list entries) in a vehicle file. A real one has a
#: few hundred (a 1000-point wind profile about 3000); PyYAML composes ~30,000 nodes a
#: second, so a 1 MB file of 100,000 nodes would take seconds before any check.
MAX_NODES = 20_000


class Reader:
    """Holds the file, its line map and the helpers that check one value."""

    def __init__(self, path: Path, lines: dict[tuple, int]):
        self.path = path
        self.lines = lines

    # -- locations -------------------------------------------------------
    @staticmethod
    def key_path(path: tuple) -> str:
        out = ""
        for part in path:
            if isinstance(part, int):
                out += f"[{part}]"
            else:
                out += ("." if out else "") + str(part)
        return out

    def line(self, path: tuple) -> int | None:
        """Line of ``path``, or of the nearest enclosing key that has one."""
        probe = tuple(path)
        while probe:
            line = self.lines.get(probe)
            if line is not None:
                return line
            probe = probe[:-1]
        return None

    def error(self, path: tuple, problem: str, expected: str | None = None) -> InputError:
        return InputError(problem, file=self.path, key=self.key_path(path) or None,
                          line=self.line(path), expected=expected)

    # -- structure -------------------------------------------------------
    def mapping(self, value: Any, path: tuple, keys: tuple[str, ...], what: str) -> dict:
        if not isinstance(value, dict):
            raise self.error(path, f"must be a mapping of {what}, got {describe(value)}",
                             "keys " + ", ".join(keys))
        for key in value:
            if not isinstance(key, str):
                error = self.error(path, f"has a key {key!r} that is not a name",
                                   "key names such as " + ", ".join(keys[:3]))
                if error.line is None:  # the top level has no line of its own: the key's
                    error = InputError(error.problem, file=self.path, key=error.key,
                                       line=self.line(path + (str(key),)),
                                       expected=error.expected)
                raise error
            if key not in keys:
                close = difflib.get_close_matches(key, keys, n=1, cutoff=0.6)
                hint = f"; did you mean '{close[0]}'?" if close else ""
                raise self.error(path + (key,), f"unknown key '{key}'{hint}",
                                 "one of " + ", ".join(keys))
        return value

    def optional_mapping(self, value: Any, path: tuple, keys: tuple[str, ...],
                         what: str) -> dict:
        """Like :meth:`mapping`, for a section that may be left out (or null)."""
        return {} if value is None else self.mapping(value, path, keys, what)

    def sequence(self, value: Any, path: tuple, what: str, limit: int) -> list:
        if not isinstance(value, list):
            raise self.error(path, f"must be a list of {what}, got {describe(value)}")
        if len(value) > limit:
            raise self.error(path, f"has {len(value)} entries, more than the {limit} accepted")
        return value

    # -- scalars ---------------------------------------------------------
    def quantity(self, data: dict, key: str, path: tuple, kind: str, *, required: bool = True,
                 default: float | None = None, minimum: float | None = None,
                 positive: bool = False, maximum: float | None = None,
                 limit_text: str | None = None) -> float | None:
        full = path + (key,)
        if key not in data or data[key] is None:
            if required:
                raise self.error(full, "is missing", _expected(kind))
            return default
        where = {"file": self.path, "key": self.key_path(full), "line": self.line(full)}
        value = to_si(data[key], kind, **where)
        shown = _show(value, kind)
        if positive and not value > 0:
            raise self.error(full, f"must be positive, got {shown}", _expected(kind))
        if minimum is not None and value < minimum:
            raise self.error(full, f"must be at least {_show(minimum, kind)}, got {shown}",
                             limit_text or _expected(kind))
        if maximum is not None and value > maximum:
            hint = ""
            if kind == "angle" and is_unitless_number(data[key]):
                shown_raw = str(data[key]).strip()
                hint = f"; bare numbers are radians: did you mean '{shown_raw} deg'?"
            raise self.error(full, f"must be at most {_show(maximum, kind)}, got {shown}{hint}",
                             limit_text or _expected(kind))
        return value

    def text(self, data: dict, key: str, path: tuple, *, required: bool = True,
             default: str = "", max_length: int = 200) -> str:
        full = path + (key,)
        if key not in data or data[key] is None:
            if required:
                raise self.error(full, "is missing", "a text")
            return default
        value = data[key]
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            value = str(value)
        if not isinstance(value, str):
            raise self.error(full, f"must be a text, got {describe(value)}")
        if len(value) > max_length:
            raise self.error(full, f"is {len(value)} characters long, more than {max_length}")
        return value

    def choice(self, data: dict, key: str, path: tuple, options: tuple[str, ...], *,
               default: str | None = None) -> str:
        full = path + (key,)
        if key not in data or data[key] is None:
            if default is None:
                raise self.error(full, "is missing", "one of " + ", ".join(options))
            return default
        value = data[key]
        if not isinstance(value, str):
            raise self.error(full, f"must be a name, got {describe(value)}",
                             "one of " + ", ".join(options))
        if value not in options:
            close = difflib.get_close_matches(value[:100], options, n=1, cutoff=0.5)
            hint = f"; did you mean '{close[0]}'?" if close else ""
            raise self.error(full, f"{describe(value)} is not a known option{hint}",
                             "one of " + ", ".join(options))
        return value

    def integer(self, data: dict, key: str, path: tuple, *, minimum: int, maximum: int) -> int:
        full = path + (key,)
        if key not in data or data[key] is None:
            raise self.error(full, "is missing", f"a whole number from {minimum} to {maximum}")
        value = data[key]
        expected = f"a whole number from {minimum} to {maximum}"
        if isinstance(value, bool) or not isinstance(value, (int, float)) \
                or (isinstance(value, float) and not (math.isfinite(value) and value.is_integer())):
            raise self.error(full, f"must be a whole number, got {describe(value)}", expected)
        if not minimum <= value <= maximum:
            raise self.error(full, f"must be from {minimum} to {maximum}, got {describe(value)}",
                             expected)
        return int(value)

    def file_path(self, data: dict, key: str, path: tuple) -> Path:
        full = path + (key,)
        value = data.get(key)
        if not isinstance(value, str) or not value.strip():
            raise self.error(full, f"must be a file path, got {describe(value)}",
                             "a path relative to the vehicle file")
        target = (self.path.parent / value).resolve()
        if target.is_dir():
            raise self.error(full, f"'{value}' is a folder, not a file ({target})",
                             "a path relative to the vehicle file")
        if not target.is_file():
            raise self.error(full, f"file '{value}' not found (looked for {target})",
                             "a path relative to the vehicle file")
        return target


def describe(value: Any) -> str:
    """A short description of a value for a message (never the repr of a container)."""
    if value is None:
        return "nothing"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, (list, tuple, set)):
        return "a list"
    if isinstance(value, bool):
        return f"the boolean {value}"
    if isinstance(value, str) and len(value) > 60:
        value = value[:60]  # repr of the head only
    text = repr(value)
    return text if len(text) < 60 else text[:57] + "..."


def _show(value: float, kind: str) -> str:
    if kind == "angle":
        return f"{math.degrees(value):.6g} deg"
    unit = {"length": "m", "mass": "kg", "time": "s", "force": "N", "speed": "m/s",
            "inertia": "kg m^2", "pressure": "Pa"}.get(kind, "")
    return f"{value:.6g} {unit}".strip()


def _expected(kind: str) -> str:

    return KINDS[kind][2]


# ---------------------------------------------------------------------------
# reading the YAML text with line numbers
# ---------------------------------------------------------------------------
def read_yaml(path: Path) -> tuple[Any, dict[tuple, int], str, str]:
    if not path.exists():
        raise InputError("file not found", file=path, expected="a vehicle file (.yaml)")
    if not path.is_file():
        raise InputError("is not a file", file=path, expected="a vehicle file (.yaml)")
    size = path.stat().st_size
    if size > MAX_FILE_BYTES:
        raise InputError(f"is {size} bytes, larger than the {MAX_FILE_BYTES} accepted",
                         file=path, expected="a vehicle file of a few kilobytes")
    raw = path.read_bytes()
    if raw.startswith(b"PK\x03\x04") or path.suffix.lower() == ".ork":
        raise InputError("is an OpenRocket design (.ork), not a vehicle file", file=path,
                         expected="a vehicle file: `aerorep import` writes one from the design "
                                  "(build, check, fly, coefficients and study also take the "
                                  ".ork itself)")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw[:exc.start].count(b"\n") + 1
        raise InputError(f"is not UTF-8 text (byte {exc.start}, line {line})", file=path,
                         expected="the file saved as UTF-8 text") from None
    try:
        node = yaml.compose(text, Loader=_LineComposer)
    except _TooManyNodes as exc:
        raise InputError(f"has more than {MAX_NODES} values (keys, values and list entries); "
                         "refusing it", file=path, line=exc.line,
                         expected="a vehicle description of a few hundred values") from None
    except yaml.MarkedYAMLError as exc:
        raise _yaml_error(path, exc) from None
    except yaml.reader.ReaderError as exc:  # a control character: no mark, a position
        line = text[:exc.position].count("\n") + 1
        raise InputError(f"holds the control character #x{exc.character:04x}", file=path,
                         line=line, expected="plain text (tabs and newlines only)") from None
    except yaml.YAMLError as exc:
        raise InputError(f"is not valid YAML: {exc}", file=path) from None
    except RecursionError:
        raise InputError("is nested too deeply", file=path,
                         expected="at most 50 levels of nesting") from None
    if node is None:
        raise InputError("is empty", file=path, expected="a vehicle description (name, body, ...)")
    lines: dict[tuple, int] = {}
    _map_lines(node, (), lines, path, set())
    try:
        data = yaml.load(text, Loader=_BoundedSafeLoader)  # noqa: S506 - a SafeLoader subclass
    except yaml.MarkedYAMLError as exc:
        raise _yaml_error(path, exc) from None
    except yaml.YAMLError as exc:
        raise InputError(f"is not valid YAML: {exc}", file=path) from None
    except RecursionError:
        raise InputError("is nested too deeply", file=path) from None
    return data, lines, text, hashlib.sha256(raw).hexdigest()


def _yaml_error(path: Path, exc: yaml.MarkedYAMLError) -> InputError:
    mark = exc.problem_mark or exc.context_mark
    line = mark.line + 1 if mark else None
    problem = exc.problem or exc.context or "cannot be read"
    if exc.context and exc.problem and exc.context not in problem:
        context = exc.context
        start = exc.context_mark
        if start is not None and mark is not None and start.line != mark.line:
            context += f" (started on line {start.line + 1})"
        problem = f"{context}: {problem}"
    return InputError(f"is not valid YAML: {problem}", file=path, line=line)


class _BoundedSafeLoader(yaml.SafeLoader):
    """SafeLoader that keeps aliases as shared references (no copies) and
    reports a value its constructors cannot build (``2020-13-45``, an integer
    of 5000 digits) as a located YAML error instead of a bare ValueError."""

    def construct_object(self, node, deep=False):
        try:
            return super().construct_object(node, deep=deep)
        except (ValueError, OverflowError, TypeError, AttributeError) as exc:
            shown = node.value if isinstance(node, yaml.ScalarNode) else node.tag
            shown = shown if len(shown) <= 40 else shown[:37] + "..."
            reason = str(exc)
            reason = reason if len(reason) <= 80 else reason[:77] + "..."
            raise yaml.constructor.ConstructorError(
                None, None, f"cannot read the value {shown!r} ({reason})",
                node.start_mark) from None


class _Alias:
    """Where an alias (``*name``) is used, in the node tree composed for line numbers.

    PyYAML's composer returns the anchored node itself for an alias, so the line
    of the alias would be lost (and a path under it would get the anchor's line).
    """

    __slots__ = ("node", "start_mark")

    def __init__(self, node, start_mark):
        self.node = node
        self.start_mark = start_mark


class _TooManyNodes(Exception):
    """The document has more than :data:`MAX_NODES` nodes (raised while composing)."""

    def __init__(self, line: int | None):
        super().__init__(line)
        self.line = line


class _LineComposer(yaml.SafeLoader):
    """SafeLoader whose node tree keeps the position of every alias (see :class:`_Alias`),
    and that stops composing past :data:`MAX_NODES` nodes."""

    nodes = 0

    def compose_node(self, parent, index):
        self.nodes += 1
        if self.nodes > MAX_NODES:
            mark = self.peek_event().start_mark
            raise _TooManyNodes(mark.line + 1 if mark else None)
        if self.check_event(yaml.AliasEvent):
            mark = self.peek_event().start_mark
            return _Alias(super().compose_node(parent, index), mark)
        return super().compose_node(parent, index)


def _map_lines(node, path: tuple, lines: dict, file: Path, seen: set, depth: int = 0) -> None:
    """Record the 1-based line of every key path; refuse duplicate keys.

    A path at or under an alias gets the line of the alias: the aliased content
    is walked once, where its anchor is, and never expanded again.
    """
    if isinstance(node, _Alias):
        lines.setdefault(path, node.start_mark.line + 1)
        return
    if depth > 50:
        raise InputError("is nested more than 50 levels deep", file=file,
                         line=node.start_mark.line + 1)
    if id(node) in seen:  # a recursive anchor: already walked
        return
    seen.add(id(node))
    lines.setdefault(path, node.start_mark.line + 1)
    if isinstance(node, yaml.MappingNode):
        keys_here: set = set()
        for key_node, value_node in node.value:
            if isinstance(key_node, _Alias):  # an aliased key: its line is where it is used
                key = key_node.node.value if isinstance(key_node.node, yaml.ScalarNode) else None
            else:
                key = key_node.value if isinstance(key_node, yaml.ScalarNode) else None
            if key is None:
                continue
            if key in keys_here:
                raise InputError(f"key '{key}' appears twice", file=file,
                                 key=Reader.key_path(path + (key,)) or None,
                                 line=key_node.start_mark.line + 1,
                                 expected="each key once")
            keys_here.add(key)
            lines[path + (key,)] = key_node.start_mark.line + 1
            _map_lines(value_node, path + (key,), lines, file, seen, depth + 1)
    elif isinstance(node, yaml.SequenceNode):
        for index, item in enumerate(node.value):
            lines[path + (index,)] = item.start_mark.line + 1
            _map_lines(item, path + (index,), lines, file, seen, depth + 1)
