"""Importer of OpenRocket ``.ork`` designs into an aerorep vehicle file.

An ``.ork`` file is a zip archive (OpenRocket 1.1 and later; older ones are
gzip-compressed or plain) holding one XML document whose root is
``<openrocket version="1.x">``: the ``<rocket>`` (stages, each with its
body components in order, and their inner components and fins nested under
``<subcomponents>``) and optionally ``<simulations>`` with the stored flight
data. All lengths in the file are metres, masses kilograms, densities
kg/m^3 (bulk), kg/m^2 (surface) or kg/m (line), angles degrees in component
elements.

:func:`import_ork` resolves every position to metres from the nose tip,
computes every component's mass from its material and geometry (or takes
OpenRocket's overrides), writes the vehicle file text and returns it with a
warning for everything it could not represent exactly.

Reading is bounded and safe: the XML goes through ``defusedxml`` (no entity
expansion, no external entities), a zip archive may hold at most
:data:`MAX_ZIP_MEMBERS` members and its XML is read up to
:data:`MAX_XML_BYTES` whatever its header claims. Every problem is an
:class:`~aerorep.errors.InputError` naming the file, the element's XML path
and what is wrong.
"""

from __future__ import annotations

import gzip
import math
import re
import zipfile
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Sequence
from xml.etree.ElementTree import Element, ParseError

import numpy as np
import pandas as pd
import yaml

from aerorep.errors import InputError, MotorFileError
from aerorep.io import ork_components as oc
from aerorep.io.ork_components import MassItem
from aerorep.vehicle.geometry import nose_radius

__all__ = [
    "import_ork", "read_ork_xml", "OrkImport", "OrkComponent", "OrkStage", "OrkMotor",
    "OrkSimulation", "MassCheck", "MAX_FILE_BYTES", "MAX_XML_BYTES", "MAX_ZIP_MEMBERS",
    "ROUGHNESS",
]

#: Largest .ork file read from disk [bytes] (real ones: 10 kB to a few MB).
MAX_FILE_BYTES = 64 * 1024 * 1024
#: Largest uncompressed XML accepted [bytes]; read in chunks up to this, so a
#: zip or gzip bomb is stopped here whatever its headers say.
MAX_XML_BYTES = 128 * 1024 * 1024
#: Most members accepted in a zip archive (OpenRocket writes the XML and decals).
MAX_ZIP_MEMBERS = 1000
#: Most stored data values read over all simulations.
MAX_DATA_VALUES = 20_000_000
#: Newest OpenRocket file-format minor version known (OpenRocket 24.12 writes 1.10).
NEWEST_MINOR = 10
#: Largest magnitude accepted for a number in a component element (SI: metres,
#: kilograms, kg/m^3, degrees); real designs stay far below, and squares and cubes
#: of anything larger can overflow.
MAX_ABS_VALUE = 1e9
#: Smallest magnitude accepted besides 0 (its square would underflow to 0 or nearly).
MIN_ABS_VALUE = 1e-30
#: Most motors in one cluster configuration, or tubes in a tube-fin set.
MAX_CLUSTER = 1000

#: OpenRocket's surface finishes and their roughness [m] (OpenRocket ``Finish``).
ROUGHNESS = {"rough": 500e-6, "unfinished": 150e-6, "normal": 60e-6, "smooth": 20e-6,
             "finishpolished": 2e-6, "polished": 2e-6, "optimum": 0.0}

#: OpenRocket fin cross-sections -> aerorep profiles (and whether exact).
_PROFILES = {"square": ("flat", True), "rounded": ("rounded", True),
             "airfoil": ("rounded", False)}

_BODY = ("nosecone", "bodytube", "transition")
_FINS = ("trapezoidfinset", "ellipticalfinset", "freeformfinset")
_RINGS = ("centeringring", "bulkhead", "engineblock")
_TUBES = ("innertube", "tubecoupler")
_PACKED = ("masscomponent", "parachute", "streamer", "shockcord")
_KNOWN_INNER = _FINS + _RINGS + _TUBES + _PACKED + ("launchlug", "railbutton", "tubefinset")
_NOT_IMPORTED = ("podset", "parallelstage", "boosterset")

#: Stored-data columns renamed to short names; the others are snake-cased.
_COLUMNS = {
    "Time": "time", "Altitude": "altitude", "Mach number": "mach",
    "CP location": "x_cp", "CG location": "x_cg", "Stability margin calibers": "stability_cal",
    "Drag coefficient": "cd", "Friction drag coefficient": "cd_friction",
    "Pressure drag coefficient": "cd_pressure", "Base drag coefficient": "cd_base",
    "Total velocity": "velocity", "Angle of attack": "alpha", "Mass": "mass",
    "Motor mass": "motor_mass", "Thrust": "thrust", "Reference length": "reference_length",
}


# ---------------------------------------------------------------------------
# results
# ---------------------------------------------------------------------------
@dataclass(frozen=True, slots=True, kw_only=True)
class OrkComponent:
    """One OpenRocket component as imported.

    Parameters
    ----------
    kind : str
        The XML element name (``nosecone``, ``trapezoidfinset``, ``parachute``...).
    name : str
        Its name in the design.
    xml_path : str
        Where it is in the file, e.g. ``rocket/stage[1]/bodytube[2]/parachute[1]``.
    stage : int
        Stage index, 0 the top stage (sustainer).
    x : float
        Fore end from the nose tip [m] (the root leading edge for fins).
    length : float
        Axial length [m].
    mass : MassItem
        Its own mass properties (without those of its subcomponents, unless
        ``mass_note`` says an override covers them).
    mass_note : str
        How the mass was found ("material", "override", "override incl. subcomponents", ...).
    represented : str
        ``body``, ``fins``, ``mass`` (mass only) or ``none``.
    """

    kind: str
    name: str
    xml_path: str
    stage: int
    x: float
    length: float
    mass: MassItem
    mass_note: str
    represented: str


@dataclass(frozen=True, slots=True, kw_only=True)
class OrkStage:
    """One stage: its name, extent and components.

    ``mass`` is the dry (structure) mass of the stage's components, motors
    excluded.
    """

    index: int
    name: str
    x_fore: float
    length: float
    components: tuple[OrkComponent, ...]
    mass: MassItem


@dataclass(frozen=True, slots=True, kw_only=True)
class OrkMotor:
    """The motor of one mount in the selected configuration.

    Parameters
    ----------
    designation, manufacturer : str
        As OpenRocket names them (``C6``, ``Estes``).
    diameter, length : float
        Motor size [m] as stored in the file.
    delay : str
        Ejection delay [s] as stored (``"5.0"``, ``"NaN"`` for plugged).
    x_fore, x_aft : float
        Motor fore and aft (nozzle) ends from the nose tip [m].
    overhang : float
        How far the motor sticks out of the mount's aft end [m].
    count : int
        Motors in the mount's cluster.
    stage : int
        Stage of the mount.
    mount : str
        XML path of the mount.
    ignition : str
        Ignition event and delay, as OpenRocket stores them.
    eng_file : Path or None
        The matching RASP ``.eng`` file found in the motor folders, if any.
    eng_designation : str or None
        The motor's name in that file.
    """

    designation: str
    manufacturer: str
    diameter: float
    length: float
    delay: str
    x_fore: float
    x_aft: float
    overhang: float
    count: int
    stage: int
    mount: str
    ignition: str
    eng_file: Path | None = None
    eng_designation: str | None = None


@dataclass(frozen=True, slots=True, kw_only=True)
class OrkSimulation:
    """One stored OpenRocket simulation.

    ``branches`` maps each data branch name (one per stage after separation;
    the first holds the whole flight of the top stage) to its DataFrame;
    ``events`` lists ``(branch, time, type)``; ``summary`` holds the
    ``<flightdata>`` attributes (maxaltitude, maxmach, ...), as floats.
    """

    name: str
    config_id: str | None
    summary: dict
    branches: dict
    events: tuple


@dataclass(frozen=True, slots=True, kw_only=True)
class MassCheck:
    """Imported structure mass and cg against OpenRocket's stored values at lift-off.

    OpenRocket stores the total mass and cg (motors included) and the motor
    mass; the structure mass is ``mass - motor_mass`` and, when one motor
    flies, the structure cg is ``(M x_cg - m_motor x_motor) / (M - m_motor)``
    with the motor's cg at its middle (OpenRocket's assumption).
    """

    simulation: str
    stored_mass: float
    computed_mass: float
    stored_cg: float | None
    computed_cg: float


@dataclass(frozen=True, slots=True, kw_only=True)
class OrkImport:
    """What :func:`import_ork` found.

    Parameters
    ----------
    yaml_text : str
        The aerorep vehicle file (YAML) of the top stage.
    warnings : tuple of str
        Everything not represented exactly, one sentence each.
    motor : OrkMotor or None
        The top stage's motor in the selected configuration.
    motors : tuple of OrkMotor
        Every motor of the selected configuration (all stages and mounts).
    config_id : str or None
        The selected motor configuration (the file's default).
    stages : tuple of OrkStage
        Every stage, top first, with its components.
    stored : dict of str to pandas.DataFrame
        Per simulation name, the stored time series of its first data branch,
        with columns ``time``, ``altitude``, ``mach``, ``x_cp``, ``x_cg``,
        ``stability_cal``, ``cd``, ``cd_friction``, ``cd_pressure``,
        ``cd_base`` (those present) and the others snake-cased.
    simulations : tuple of OrkSimulation
        All stored simulations with all branches and events.
    mass_checks : tuple of MassCheck
        Imported mass and cg against the stored values, per simulation.
    dry : MassItem
        The vehicle's dry mass properties as written (top stage, motor case included).
    inertia_notes : tuple of str
        What the inertias approximate.
    version : str
        The file format version (``1.10``).
    creator : str
        The program that wrote the file.
    stages_yaml_text : str or None
        For a design of two or more stages, the multi-stage vehicle file (``stages:``,
        read by :func:`aerorep.io.stages_yaml.load_stack`) of the whole stack; None
        for a single stage. ``yaml_text`` stays the top stage alone.
    stages_warnings : tuple of str
        What the multi-stage file does not represent exactly (also in its header).
    """

    yaml_text: str
    warnings: tuple[str, ...]
    motor: OrkMotor | None
    motors: tuple[OrkMotor, ...]
    config_id: str | None
    stages: tuple[OrkStage, ...]
    stored: dict
    simulations: tuple[OrkSimulation, ...]
    mass_checks: tuple[MassCheck, ...]
    dry: MassItem
    inertia_notes: tuple[str, ...]
    version: str
    creator: str
    stages_yaml_text: str | None = None
    stages_warnings: tuple[str, ...] = ()


# ---------------------------------------------------------------------------
# reading the file
# ---------------------------------------------------------------------------
def _read_bounded(stream, name: str, what: str) -> bytes:
    chunks, total = [], 0
    while True:
        chunk = stream.read(1 << 20)
        if not chunk:
            break
        total += len(chunk)
        if total > MAX_XML_BYTES:
            raise InputError(f"{what} expands to more than {MAX_XML_BYTES} bytes; refusing it "
                             "(a compression bomb or not an OpenRocket design)", file=name,
                             expected=f"an .ork whose XML is under {MAX_XML_BYTES} bytes")
        chunks.append(chunk)
    return b"".join(chunks)


def read_ork_xml(path: str | Path) -> bytes:
    """The XML document of an ``.ork`` file: unzipped, gunzipped or as is.

    Parameters
    ----------
    path : str or Path
        The ``.ork`` file (zip, gzip or plain XML).

    Returns
    -------
    bytes
        The XML, at most :data:`MAX_XML_BYTES` long.

    Raises
    ------
    InputError
        Missing or unreadable file, too large, a corrupt or truncated archive,
        an archive with no OpenRocket XML, or too many members.
    """
    path = Path(path)
    name = str(path)
    try:
        if path.is_dir():
            raise InputError("is a directory, not an OpenRocket file", file=name,
                             expected="an OpenRocket .ork file")
        size = path.stat().st_size
    except FileNotFoundError:
        raise InputError("OpenRocket file not found", file=name,
                         expected="the path of an existing .ork file") from None
    except OSError as exc:
        raise InputError(f"cannot access the file ({exc.strerror or exc})", file=name) from None
    if size > MAX_FILE_BYTES:
        raise InputError(f"file too large ({size} bytes); refusing to read it", file=name,
                         expected=f"an .ork file under {MAX_FILE_BYTES} bytes")
    try:
        with path.open("rb") as handle:
            head = handle.read(4)
            handle.seek(0)
            if head.startswith(b"PK"):
                return _from_zip(handle, name)
            if head.startswith(b"\x1f\x8b"):
                try:
                    with gzip.GzipFile(fileobj=handle) as gz:
                        return _read_bounded(gz, name, "the gzip-compressed design")
                except (OSError, EOFError, zlib.error) as exc:
                    raise InputError(f"corrupt or truncated gzip data ({exc})", file=name,
                                     expected="an .ork file as OpenRocket saved it") from None
            return _read_bounded(handle, name, "the file")
    except OSError as exc:
        raise InputError(f"cannot read the file ({exc.strerror or exc})", file=name) from None


def _from_zip(handle, name: str) -> bytes:
    try:
        archive = zipfile.ZipFile(handle)
    except (zipfile.BadZipFile, zlib.error, EOFError, ValueError) as exc:
        raise InputError(f"corrupt or truncated zip archive ({exc})", file=name,
                         expected="an .ork file as OpenRocket saved it") from None
    with archive:
        members = archive.infolist()
        if len(members) > MAX_ZIP_MEMBERS:
            raise InputError(f"zip archive has {len(members)} members; refusing it", file=name,
                             expected=f"at most {MAX_ZIP_MEMBERS} (OpenRocket writes the "
                                      "design and its decals)")
        files = [m for m in members if not m.is_dir()]
        candidates = ([m for m in files if m.filename.lower().endswith((".ork", ".xml"))
                       and "/" not in m.filename.strip("/")]
                      or [m for m in files if m.filename.lower().endswith((".ork", ".xml"))])
        if not candidates:
            listing = ", ".join(m.filename for m in files[:5]) or "nothing"
            raise InputError(f"zip archive holds no OpenRocket XML (it holds {listing})",
                             file=name, expected="a zip with rocket.ork inside, as OpenRocket "
                                                 "saves it")
        chosen = next((m for m in candidates if m.filename == "rocket.ork"), candidates[0])
        if chosen.file_size > MAX_XML_BYTES:  # zipfile never inflates past this size
            raise InputError(f"zip member {chosen.filename!r} expands to more than "
                             f"{MAX_XML_BYTES} bytes ({chosen.file_size}); refusing it (a "
                             "compression bomb or not an OpenRocket design)", file=name,
                             expected=f"an .ork whose XML is under {MAX_XML_BYTES} bytes")
        try:
            with archive.open(chosen) as member:
                return _read_bounded(member, name, f"zip member {chosen.filename!r}")
        except (zipfile.BadZipFile, zlib.error, EOFError, NotImplementedError,
                RuntimeError) as exc:
            raise InputError(f"cannot unpack zip member {chosen.filename!r} ({exc})", file=name,
                             expected="an .ork file as OpenRocket saved it") from None


def _parse_xml(data: bytes, name: str) -> Element:
    import defusedxml
    import defusedxml.ElementTree as safe_et

    stripped = data.lstrip()
    if not stripped.startswith(b"<"):
        raise InputError("not an OpenRocket file: neither a zip archive, gzip data nor XML",
                         file=name, expected="an .ork file as OpenRocket saved it")
    try:
        root = safe_et.fromstring(data, forbid_dtd=False, forbid_entities=True,
                                  forbid_external=True)
    except defusedxml.DefusedXmlException as exc:
        raise InputError(f"XML refused: it declares entities or external references "
                         f"({type(exc).__name__}); OpenRocket never writes them", file=name,
                         expected="an .ork file as OpenRocket saved it") from None
    except ParseError as exc:
        line = getattr(exc, "position", (None, None))[0]
        raise InputError(f"not well-formed XML ({exc})", file=name, line=line,
                         expected="an .ork file as OpenRocket saved it") from None
    if root.tag != "openrocket":
        raise InputError(f"XML root is <{root.tag}>, not <openrocket>", file=name,
                         expected="an OpenRocket design")
    return root


# ---------------------------------------------------------------------------
# element access with XML paths
# ---------------------------------------------------------------------------
class _Node:
    """An element with its XML path, for error messages."""

    __slots__ = ("el", "path", "file")

    def __init__(self, el: Element, path: str, file: str):
        self.el, self.path, self.file = el, path, file

    def error(self, problem: str, key: str | None = None, expected: str | None = None):
        where = self.path + (f"/{key}" if key else "")
        return InputError(problem, file=self.file, key=where, expected=expected)

    def children(self, container: str = "subcomponents") -> list[_Node]:
        sub = self.el.find(container)
        if sub is None:
            return []
        counts: dict[str, int] = {}
        out = []
        for child in sub:
            if not isinstance(child.tag, str):
                continue
            counts[child.tag] = counts.get(child.tag, 0) + 1
            out.append(_Node(child, f"{self.path}/{child.tag}[{counts[child.tag]}]", self.file))
        return out

    def has(self, tag: str) -> bool:
        return self.el.find(tag) is not None

    def text(self, tag: str, default: str | None = None) -> str | None:
        el = self.el.find(tag)
        if el is None or el.text is None:
            return default
        return el.text.strip()

    def number(self, tag: str, *, default: float | None = None, required: bool = True,
               auto: bool = False, minimum: float | None = None):
        """A number element; ``"auto"`` (or ``"auto 0.0125"``) gives ("auto", value)."""
        raw = self.text(tag)
        if raw is None:
            if default is not None or not required:
                return default
            raise self.error(f"missing <{tag}> in <{self.el.tag}>", tag,
                             "the element OpenRocket writes for this component")
        fallback = None
        if auto and raw.lower().startswith("auto"):
            rest = raw[4:].strip()
            if rest:
                fallback = self._float(rest, tag)
            return ("auto", fallback)
        value = self._float(raw, tag)
        if minimum is not None and value < minimum:
            raise self.error(f"<{tag}> is {value:g}, below {minimum:g}", tag,
                             f"a value >= {minimum:g}")
        return value

    def count(self, tag: str, *, default: float, limit: int = 64,
              what: str = "instances") -> int:
        """A whole number element (a fin or instance count), 0 to ``limit``."""
        value = self.number(tag, default=default)
        if value != round(value):
            raise self.error(f"<{tag}> is {value:g}, not a whole number", tag,
                             f"a whole number of {what}")
        if not 0 <= value <= limit:
            raise self.error(f"{value:g} {what}", tag, f"0 to {limit}")
        return int(value)

    def _float(self, raw: str, tag: str) -> float:
        try:
            value = float(raw)
        except ValueError:
            raise self.error(f"<{tag}> is {raw[:40]!r}, not a number", tag,
                             "a number in SI units") from None
        if not math.isfinite(value):
            raise self.error(f"<{tag}> is {raw[:40]!r}, not finite", tag, "a finite number")
        if abs(value) > MAX_ABS_VALUE or 0.0 < abs(value) < MIN_ABS_VALUE:
            raise self.error(f"<{tag}> is {value:g}, out of any sensible range", tag,
                             f"0, or a number in SI units of magnitude {MIN_ABS_VALUE:g} to "
                             f"{MAX_ABS_VALUE:g}")
        return value

    def boolean(self, tag: str, default: bool = False) -> bool:
        raw = self.text(tag)
        return default if raw is None else raw.lower() == "true"

    def density(self, tag: str = "material", default: float | None = None) -> float:
        el = self.el.find(tag)
        if el is None:
            if default is not None:
                return default
            raise self.error(f"missing <{tag}> in <{self.el.tag}>", tag,
                             "a material with its density")
        raw = el.get("density")
        if raw is None:
            raise self.error(f"<{tag}> has no density attribute", tag,
                             '<material type="bulk" density="680.0">')
        try:
            value = float(raw)
        except ValueError:
            raise self.error(f"<{tag}> density {raw!r} is not a number", tag) from None
        if not math.isfinite(value) or value < 0 or value > MAX_ABS_VALUE:
            raise self.error(f"<{tag}> density {raw[:40]!r} is not a density >= 0", tag,
                             f"a density from 0 to {MAX_ABS_VALUE:g} kg/m^3")
        return value


# ---------------------------------------------------------------------------
# the walk
# ---------------------------------------------------------------------------
@dataclass
class _Part:
    node: _Node
    kind: str
    stage: int
    length: float
    fore: object  # float or ("auto", fallback)
    aft: object
    x: float = 0.0
    r_fore: float = 0.0
    r_aft: float = 0.0


@dataclass
class _State:
    file: str
    config: str | None
    warnings: list[str] = field(default_factory=list)
    components: list[OrkComponent] = field(default_factory=list)
    all_motors: list[tuple] = field(default_factory=list)  # (config id, OrkMotor)
    fins: list[dict] = field(default_factory=list)
    items: dict = field(default_factory=dict)  # stage -> list[MassItem]
    finishes: list[str] = field(default_factory=list)

    def warn(self, text: str) -> None:
        if text not in self.warnings:
            self.warnings.append(text)


def _position(node: _Node, parent_x: float, parent_len: float, length: float,
              prev_end: float) -> float:
    """Absolute fore end [m] of an inner component, from its position element."""
    el = node.el.find("axialoffset")
    method = el.get("method") if el is not None else None
    if el is None:
        el = node.el.find("position")
        method = el.get("type") if el is not None else None
    if el is None:
        return parent_x
    value = node._float((el.text or "").strip(), el.tag)
    method = (method or "top").lower()
    if method == "top":
        return parent_x + value
    if method == "middle":
        return parent_x + (parent_len - length) / 2.0 + value
    if method == "bottom":
        return parent_x + parent_len - length + value
    if method == "after":
        return prev_end + value
    if method == "absolute":
        return value
    raise node.error(f"unknown position method {method!r}", el.tag,
                     "top, middle, bottom, after or absolute")


def _radius_value(node: _Node, tag: str):
    value = node.number(tag, auto=True)
    if isinstance(value, float) and value < 0.0:
        raise node.error(f"<{tag}> is {value:g}, a negative radius", tag, "a radius >= 0 m")
    return value


def _shape(node: _Node, state: _State, what: str, length: float, radius: float):
    """aerorep shape and parameter of an OpenRocket nose or transition shape."""
    shape = (node.text("shape") or "conical").lower()
    k = node.number("shapeparameter", required=False)
    label = f"{what} {node.text('name', '')!r}"
    if shape == "conical":
        return "conical", None
    if shape == "ellipsoid":
        return "elliptical", None
    if shape == "ogive":
        k = 1.0 if k is None else k
        if k >= 1.0 - 1e-9:
            return "tangent_ogive", None
        if k <= 1e-3:
            return "conical", None
        # OpenRocket's ogive of parameter k is the circular arc through the tip and the
        # base whose centre sits at x = L / k on a line below the axis; its radius:
        rho = math.sqrt((length ** 2 + radius ** 2)
                        * (((2.0 - k) * length) ** 2 + (k * radius) ** 2)
                        / (4.0 * (k * radius) ** 2))
        rho_t = (radius ** 2 + length ** 2) / (2.0 * radius)
        return "secant_ogive", rho / rho_t
    if shape == "power":
        k = 0.5 if k is None else k
        if k <= 0.0:
            state.warn(f"{label}: power series with exponent 0 (a cylinder) written as "
                       "exponent 0.001")
            k = 1e-3
        return "power", min(k, 1.0)
    if shape == "parabolic":
        return "parabolic", min(max(1.0 if k is None else k, 0.0), 1.0)
    if shape == "haack":
        return "haack", min(max(0.0 if k is None else k, 0.0), 2.0 / 3.0)
    state.warn(f"{label}: unknown shape {shape!r}, written as conical")
    return "conical", None


def _overrides(node: _Node, own: MassItem, x: float, length: float) -> tuple[MassItem, str, bool]:
    """Apply <overridemass>/<overridecg> to a component's own mass (not subcomponents)."""
    note = "material"
    mass_sub = node.boolean("overridesubcomponentsmass")
    cg_sub = node.boolean("overridesubcomponentscg")
    if node.has("overridemass") and not mass_sub:
        own = oc.scale_to_mass(own, node.number("overridemass", minimum=0.0), length)
        note = "override"
    if node.has("overridecg") and not cg_sub:
        own = oc.move_cg(own, x + node.number("overridecg"))
        note += ", cg override"
    return own, note, mass_sub or cg_sub


def _subtree_override(node: _Node, total: MassItem, x: float, length: float) -> MassItem:
    if node.has("overridemass") and node.boolean("overridesubcomponentsmass"):
        total = oc.scale_to_mass(total, node.number("overridemass", minimum=0.0), length)
    if node.has("overridecg") and node.boolean("overridesubcomponentscg"):
        total = oc.move_cg(total, x + node.number("overridecg"))
    return total


def _record(state: _State, node: _Node, stage: int, x: float, length: float, item: MassItem,
            note: str, represented: str) -> None:
    state.components.append(OrkComponent(kind=node.el.tag, name=node.text("name", "") or "",
                                         xml_path=node.path, stage=stage, x=x, length=length,
                                         mass=item, mass_note=note, represented=represented))


def _cluster_count(node: _Node) -> int:
    raw = (node.text("clusterconfiguration") or "single").lower()
    if raw == "single":
        return 1
    if raw == "double":
        return 2
    match = re.match(r"(\d+)", raw)
    if not match:
        return 1
    if len(match.group(1)) > 6 or int(match.group(1)) > MAX_CLUSTER:
        raise node.error(f"a cluster configuration {raw[:40]!r} of more than {MAX_CLUSTER} "
                         "motors", "clusterconfiguration", "a cluster such as '3-ring'")
    return int(match.group(1))


def _instances(node: _Node) -> tuple[int, float]:
    count = node.count("instancecount", default=1.0)
    sep = node.number("instanceseparation", default=0.0)
    return max(count, 1), sep


def _inner(state: _State, node: _Node, stage: int, parent_x: float, parent_len: float,
           parent_inner_r: float, siblings: Sequence[_Node], prev_end: float,
           body_r_at) -> tuple[MassItem, float]:
    """Mass of one inner/attached component and its subtree; returns (mass, its aft end)."""
    kind = node.el.tag
    name = node.text("name", "") or ""
    label = f"{kind} {name!r}"
    if kind in _NOT_IMPORTED:
        state.warn(f"{label} ({node.path}): pods and side boosters are not imported (neither "
                   "their aerodynamics nor their mass)")
        return oc.EMPTY, prev_end
    if kind not in _KNOWN_INNER:
        state.warn(f"{label} ({node.path}): unknown component type, not imported (neither "
                   "aerodynamics nor mass)")
        return oc.EMPTY, prev_end
    represented = "mass"
    radial = node.number("radialposition", default=0.0) if kind in _PACKED + _RINGS + _TUBES \
        else 0.0
    # -- geometry and own mass ------------------------------------------------------------
    if kind in _FINS:
        return _fin_set(state, node, stage, parent_x, parent_len, prev_end, body_r_at)
    if kind in _PACKED:
        length = node.number("packedlength", default=0.0, auto=True)
        if isinstance(length, tuple):
            length = length[1] or 0.0
        x = _position(node, parent_x, parent_len, length, prev_end)
        radius = node.number("packedradius", default=0.0, auto=True)
        if isinstance(radius, tuple):  # automatic: fills the parent's bore
            radius = parent_inner_r
        if kind == "masscomponent":
            mass = node.number("mass", minimum=0.0)
        elif kind == "parachute":
            d = node.number("diameter", minimum=0.0)
            mass = (node.density("material") * math.pi * d * d / 4.0
                    + node.number("linecount", default=0.0) * node.number("linelength",
                                                                           default=0.0)
                    * node.density("linematerial", default=0.0))
        elif kind == "streamer":
            mass = (node.number("striplength", minimum=0.0) * node.number("stripwidth",
                                                                          minimum=0.0)
                    * node.density("material"))
        else:
            mass = node.number("cordlength", minimum=0.0) * node.density("material")
        own = oc.point_cylinder(mass, x, length, radius, radial)
    elif kind in _RINGS or kind in _TUBES:
        length = node.number("length", minimum=0.0)
        x = _position(node, parent_x, parent_len, length, prev_end)
        outer = node.number("outerradius", auto=True, minimum=0.0)
        if isinstance(outer, tuple):
            outer = parent_inner_r
        elif outer > 1.1 * parent_inner_r and parent_inner_r > 0.0:  # 10 %: OpenRocket
            # designs often hold a bulkhead of the body tube's bore in a coupler
            state.warn(f"{label} ({node.path}): its outer radius {outer * 1e3:.4g} mm does "
                       f"not fit the {parent_inner_r * 1e3:.4g} mm bore it sits in; its mass "
                       "is counted as the design gives it")
        if kind == "centeringring":
            inner = node.number("innerradius", auto=True)
            if isinstance(inner, tuple):
                inner = _auto_inner_radius(siblings, node, parent_x, parent_len, x, length)
        elif kind == "bulkhead":
            inner = 0.0
        else:
            inner = outer - node.number("thickness", minimum=0.0)
        count = _cluster_count(node) if kind == "innertube" else 1
        if kind == "innertube" and count > 1:
            state.warn(f"{label}: a cluster of {count} tubes; their mass is counted, their "
                       "off-axis positions taken at the tube's radius for the inertias")
            radial = max(radial, outer * node.number("clusterscale", default=1.0))
        own = oc.ring(node.density(), x, length, outer, inner, count, radial)
        inner_r_for_children = max(inner, 0.0)
    elif kind == "launchlug":
        length = node.number("length", minimum=0.0)
        x = _position(node, parent_x, parent_len, length, prev_end)
        outer = node.number("radius", minimum=0.0)
        own = oc.ring(node.density(), x, length, outer, outer - node.number("thickness"),
                      1, float(body_r_at(x + length / 2)) + outer)
        state.warn(f"{label}: counted as mass; its drag is not modelled by aerorep")
    elif kind == "railbutton":
        d_o = node.number("outerdiameter", minimum=0.0)
        d_i = node.number("innerdiameter", minimum=0.0)
        height = node.number("height", minimum=0.0)
        base = node.number("baseheight", default=0.0)
        flange = node.number("flangeheight", default=0.0)
        length = d_o
        x = _position(node, parent_x, parent_len, length, prev_end)
        volume = math.pi / 4 * (d_o * d_o * (base + flange)
                                + d_i * d_i * max(height - base - flange, 0.0))
        own = oc.point_cylinder(node.density() * volume, x, length, d_o / 2,
                                float(body_r_at(x + length / 2)) + height / 2)
        state.warn(f"{label}: counted as mass; its drag is not modelled by aerorep")
    else:  # tubefinset
        length = node.number("length", minimum=0.0)
        x = _position(node, parent_x, parent_len, length, prev_end)
        body_r = float(body_r_at(x + length / 2))
        outer = node.number("radius", auto=True)
        if isinstance(outer, tuple):
            outer = body_r
        count = int(node.number("fincount", default=6.0))
        if not 0 <= count <= MAX_CLUSTER:
            raise node.error(f"{count} tube fins in one set", "fincount",
                             f"at most {MAX_CLUSTER}")
        own = oc.ring(node.density(), x, length, outer, outer - node.number("thickness"),
                      count, body_r + outer)
        state.warn(f"{label}: tube fins are not modelled by aerorep (their normal force, CP "
                   "and drag are missing); counted as mass only")
    if kind in ("launchlug", "railbutton", "centeringring", "bulkhead", "engineblock",
                "tubecoupler", "masscomponent", "parachute", "shockcord", "streamer"):
        n, sep = _instances(node)
        if n > 1:
            own = MassItem(mass=own.mass * n, cg=own.cg + (n - 1) * sep / 2,
                           pitch_inertia=own.pitch_inertia * n + own.mass * n
                           * ((n * n - 1) * sep * sep / 12.0),
                           roll_inertia=own.roll_inertia * n)
    own, note, sub_override = _overrides(node, own, x, length)
    if node.el.find("motormount") is not None:
        _motor(state, node, stage, x, length)
    # -- children ---------------------------------------------------------------------------
    child_items = []
    children = node.children()
    if children and kind in _TUBES:
        child_prev = x
        for child in children:
            item, child_prev = _inner(state, child, stage, x, length, inner_r_for_children,
                                      children, child_prev, body_r_at)
            child_items.append(item)
    elif children:
        state.warn(f"{label} ({node.path}): has subcomponents, which OpenRocket does not "
                   "allow here; they are not imported")
    _record(state, node, stage, x, length, own, note, represented)
    total = oc.combine([own] + child_items)
    if sub_override:
        total = _subtree_override(node, total, x, length)
        state.components[-1] = _replace_note(state.components[-1], total)
    return total, x + length


def _replace_note(comp: OrkComponent, total: MassItem) -> OrkComponent:
    from dataclasses import replace
    return replace(comp, mass=total, mass_note="override incl. subcomponents")


def _auto_inner_radius(siblings: Sequence[_Node], me: _Node, parent_x: float,
                       parent_len: float, x: float, length: float) -> float:
    """OpenRocket's automatic inner radius of a centering ring: the outer radius of the
    largest inner tube it overlaps (0 if none)."""
    best = 0.0
    prev = parent_x
    for sib in siblings:
        if sib is me or sib.el.tag != "innertube":
            continue
        try:
            slen = sib.number("length")
            sx = _position(sib, parent_x, parent_len, slen, prev)
            r = sib.number("outerradius")
        except InputError:
            continue
        if isinstance(r, float) and sx <= x + length and x <= sx + slen:
            best = max(best, r)
    return best


def _fin_set(state: _State, node: _Node, stage: int, parent_x: float, parent_len: float,
             prev_end: float, body_r_at) -> tuple[MassItem, float]:
    kind = node.el.tag
    name = node.text("name", "") or ""
    label = f"{kind} {name!r}"
    count = node.count("fincount", what="fins in one set",
                       default=node.count("instancecount", default=3.0,
                                          what="fins in one set"))
    thickness = node.number("thickness", minimum=0.0)
    if kind == "trapezoidfinset":
        root = node.number("rootchord", minimum=0.0)
        tip = node.number("tipchord", minimum=0.0)
        span = node.number("height", minimum=0.0)
        sweep = node.number("sweeplength", required=False)
        if sweep is None:
            sweep = span * math.tan(math.radians(node.number("sweepangle", default=0.0)))
        planform = oc.trapezoid_planform(root, tip, span, sweep)
    elif kind == "ellipticalfinset":
        root = node.number("rootchord", minimum=0.0)
        span = node.number("height", minimum=0.0)
        planform = oc.ellipse_planform(root, span)
    else:
        pts_el = node.el.find("finpoints")
        if pts_el is None:
            raise node.error("missing <finpoints> in <freeformfinset>", "finpoints",
                             '<point x="0" y="0"/> ... the fin outline')
        points = []
        for j, p in enumerate(pts_el.findall("point"), start=1):
            try:
                point = (float(p.get("x")), float(p.get("y")))
                if not all(math.isfinite(v) and abs(v) <= MAX_ABS_VALUE for v in point):
                    raise ValueError("not a finite coordinate")
                points.append(point)
            except (TypeError, ValueError):
                raise node.error(f"point {j} needs numeric x and y attributes",
                                 f"finpoints/point[{j}]", '<point x="0.025" y="0.03"/>') \
                    from None
        if len(points) < 3:
            raise node.error(f"a freeform fin needs at least 3 points, got {len(points)}",
                             "finpoints")
        planform = oc.polygon_planform(points)
    root = planform.root_chord
    if root <= 0.0 or planform.span <= 0.0 or planform.area <= 0.0:
        raise node.error(f"fin of root chord {root:g} m, span {planform.span:g} m and area "
                         f"{planform.area:g} m^2 is degenerate", expected="a fin with area")
    x = _position(node, parent_x, parent_len, root, prev_end)
    body_r = float(body_r_at(x + root / 2))
    density = node.density()
    own = oc.fin_set_mass(planform, count=count, thickness=thickness, density=density,
                          x_root_le=x, body_radius=body_r)
    parts = [own]
    tab_h = node.number("tabheight", default=0.0)
    tab_l = node.number("tablength", default=0.0)
    if tab_h > 0 and tab_l > 0:
        tab_el = node.el.find("tabposition")
        rel = (tab_el.get("relativeto") if tab_el is not None else "front") or "front"
        offset = node._float((tab_el.text or "0").strip(), "tabposition") \
            if tab_el is not None else 0.0
        start = {"front": 0.0, "top": 0.0, "center": (root - tab_l) / 2,
                 "middle": (root - tab_l) / 2, "end": root - tab_l,
                 "bottom": root - tab_l}.get(rel.lower(), 0.0) + offset
        tab = oc.trapezoid_planform(tab_l, tab_l, tab_h, 0.0)
        tab_item = oc.fin_set_mass(tab, count=count, thickness=thickness, density=density,
                                   x_root_le=x + start, body_radius=max(body_r - tab_h, 0.0))
        parts.append(tab_item)
    fillet = node.number("filletradius", default=0.0)
    if fillet > 0.0:
        # a concave fillet on each side of each root: cross-section r^2 (1 - pi/4)
        fillet_mass = (node.density("filletmaterial", default=density) * 2.0 * fillet ** 2
                       * (1.0 - math.pi / 4.0) * root * count)
        parts.append(oc.point_cylinder(fillet_mass, x, root, 0.0, body_r))
    own = oc.combine(parts)
    own, note, sub = _overrides(node, own, x, root)
    if sub:
        own = _subtree_override(node, own, x, root)
    _record(state, node, stage, x, root, own, note, "fins")
    if node.children():
        state.warn(f"{label} ({node.path}): subcomponents of a fin set are not imported")
    # -- the aerodynamic fin set ------------------------------------------------------------
    cross = (node.text("crosssection") or "square").lower()
    profile, exact = _PROFILES.get(cross, ("flat", False))
    if not exact:
        state.warn(f"{label}: cross-section {cross!r} written as profile {profile!r}")
    cant = node.number("cant", default=0.0)
    if abs(cant) > 15.0:
        state.warn(f"{label}: cant {cant:g} deg clipped to the vehicle file's 15 deg")
        cant = math.copysign(15.0, cant)
    if kind == "trapezoidfinset":
        fins = dict(count=count, root_chord=root, tip_chord=planform.x[2] - planform.x[1],
                    span=planform.span, sweep=planform.x[1])
    else:
        eq = oc.equivalent_trapezoid(planform)
        what = "elliptical" if kind == "ellipticalfinset" else "freeform"
        area_text = ("same root chord, span and area" if eq.area_matched else
                     "same root chord and span; its area could NOT be matched (tip chord "
                     "clipped to 0)")
        state.warn(
            f"{label}: {what} fins written as an equivalent trapezoid ({area_text}, area "
            f"centroid matched along x to {abs(eq.centroid_error) * 1e3:.2g} mm; spanwise "
            f"centroid off by {eq.spanwise_centroid_error * 1e3:+.2g} mm): root "
            f"{eq.root_chord:.4g} m, tip {eq.tip_chord:.4g} m, span {eq.span:.4g} m, sweep "
            f"{eq.sweep:.4g} m")
        fins = dict(count=count, root_chord=eq.root_chord, tip_chord=eq.tip_chord,
                    span=eq.span, sweep=eq.sweep)
    if count > 64:
        raise node.error(f"{count} fins in one set", "fincount", "at most 64")
    if count < 1:  # OpenRocket keeps an empty set; a vehicle file's count is 1 to 64
        state.warn(f"{label}: a fin set of {count} fins, left out of the vehicle file")
        return own, x + root
    fins.update(thickness=thickness, profile=profile, leading_edge=x, cant=cant, stage=stage,
                label=label)
    state.fins.append(fins)
    return own, x + root


def _motor(state: _State, node: _Node, stage: int, x: float, length: float) -> None:
    mount = node.el.find("motormount")
    for j, chosen in enumerate(mount.findall("motor"), start=1):
        _one_motor(state, node, stage, x, length, mount, chosen, j)


def _one_motor(state: _State, node: _Node, stage: int, x: float, length: float, mount,
               chosen, j: int) -> None:
    config = chosen.get("configid")
    mnode = _Node(chosen, node.path + f"/motormount/motor[{j}]", state.file)
    mlen = mnode.number("length", minimum=0.0)
    overhang = _Node(mount, node.path + "/motormount", state.file).number("overhang",
                                                                          default=0.0)
    x_aft = x + length + overhang
    ignition = "automatic"
    for ig in mount.findall("ignitionconfiguration"):
        if ig.get("configid") == config:
            ignition = f"{ig.findtext('ignitionevent', 'automatic')} + " \
                       f"{ig.findtext('ignitiondelay', '0')} s"
    state.all_motors.append((config, OrkMotor(
        designation=mnode.text("designation") or "",
        manufacturer=mnode.text("manufacturer") or "",
        diameter=mnode.number("diameter", minimum=0.0), length=mlen,
        delay=mnode.text("delay") or "", x_fore=x_aft - mlen, x_aft=x_aft, overhang=overhang,
        count=_cluster_count(node), stage=stage, mount=node.path, ignition=ignition)))


# ---------------------------------------------------------------------------
# body parts
# ---------------------------------------------------------------------------
def _collect_body(root: _Node, state: _State) -> tuple[list[_Part], list[tuple[str, _Node]]]:
    rocket_el = root.el.find("rocket")
    if rocket_el is None:
        raise root.error("no <rocket> element", "rocket", "an OpenRocket design")
    rnode = _Node(rocket_el, "rocket", state.file)
    stages = [c for c in rnode.children() if c.el.tag == "stage"]
    for c in rnode.children():
        if c.el.tag != "stage":
            state.warn(f"<{c.el.tag}> directly under the rocket ({c.path}) is not imported")
    if not stages:
        raise rnode.error("the rocket has no <stage>", "subcomponents/stage",
                          "at least one stage with a nose cone and body tubes")
    parts: list[_Part] = []
    stage_nodes = []
    for s, stage in enumerate(stages):
        stage_nodes.append((stage.text("name", f"stage {s + 1}"), stage))
        for comp in stage.children():
            kind = comp.el.tag
            if kind not in _BODY:
                if kind in _NOT_IMPORTED:
                    state.warn(f"{kind} {comp.text('name', '')!r} ({comp.path}): pods and side "
                               "boosters are not imported (neither aerodynamics nor mass)")
                else:
                    state.warn(f"{kind} {comp.text('name', '')!r} ({comp.path}): unknown "
                               "component in a stage, not imported")
                continue
            length = comp.number("length", minimum=0.0)
            if kind == "nosecone":
                flipped = comp.boolean("isflipped")
                r = _radius_value(comp, "aftradius" if comp.has("aftradius") else "radius")
                fore, aft = (r, 0.0) if flipped else (0.0, r)
            elif kind == "bodytube":
                r = _radius_value(comp, "radius")
                fore = aft = r
            else:
                fore, aft = _radius_value(comp, "foreradius"), _radius_value(comp, "aftradius")
            parts.append(_Part(node=comp, kind=kind, stage=s, length=length, fore=fore, aft=aft))
    return parts, stage_nodes


def _resolve_radii(parts: list[_Part], state: _State) -> None:
    """Resolve OpenRocket's automatic radii from the neighbouring parts."""
    for _ in range(len(parts) + 2):
        changed = False
        for i, p in enumerate(parts):
            prev_aft = parts[i - 1].aft if i > 0 else None
            next_fore = parts[i + 1].fore if i + 1 < len(parts) else None
            if p.kind == "bodytube" and isinstance(p.fore, tuple):
                src = prev_aft if isinstance(prev_aft, float) else next_fore
                if isinstance(src, float):
                    p.fore = p.aft = src
                    changed = True
                continue
            if isinstance(p.fore, tuple) and isinstance(prev_aft, float):
                p.fore, changed = prev_aft, True
            if isinstance(p.aft, tuple) and isinstance(next_fore, float):
                p.aft, changed = next_fore, True
        if not changed:
            break
    for p in parts:
        for end in ("fore", "aft"):
            value = getattr(p, end)
            if isinstance(value, tuple):
                if value[1] is None:
                    raise p.node.error("automatic radius with no neighbour to take it from",
                                       expected="a radius, or a neighbouring part")
                setattr(p, end, value[1])
        p.r_fore, p.r_aft = float(p.fore), float(p.aft)


def _body_radius_function(parts: list[_Part], shapes: dict):
    xs = []
    for p in parts:
        xs.append((p.x, p.x + p.length, p))

    def radius(x):
        x = float(x)
        for x0, x1, p in xs:
            if x0 - 1e-12 <= x <= x1 + 1e-12 and p.length > 0:
                return float(_part_radius(p, shapes[id(p)], np.array([x - x0]))[0])
        return parts[-1].r_aft if xs and x > xs[-1][1] else (parts[0].r_fore if parts else 0.0)
    return radius


def _part_radius(p: _Part, shape, xi: np.ndarray) -> np.ndarray:
    xi = np.clip(np.asarray(xi, dtype=float), 0.0, p.length)
    if p.kind == "bodytube" or p.length <= 0:
        return np.full_like(xi, p.r_fore)
    name, param = shape
    lo, hi = min(p.r_fore, p.r_aft), max(p.r_fore, p.r_aft)
    if hi - lo <= 0:
        return np.full_like(xi, lo)
    if p.r_fore <= p.r_aft:  # grows aft: the shape's tip at the fore end
        return lo + nose_radius(name, xi, p.length, hi - lo, param)
    return lo + nose_radius(name, p.length - xi, p.length, hi - lo, param)


def _body_part_mass(state: _State, p: _Part, shape, body_r_at) -> MassItem:
    node = p.node
    thickness_raw = node.text("thickness") or "0"
    filled = node.boolean("filled") or thickness_raw.lower() == "filled"
    thickness = 0.0 if filled else node.number("thickness", minimum=0.0)
    density = node.density()
    if p.kind == "bodytube":
        r = p.r_fore
        inner = 0.0 if filled else max(r - thickness, 0.0)
        items = [oc.ring(density, p.x, p.length, r, inner)]
    else:
        items = [oc.shell_of_revolution(density, p.x, p.length,
                                        lambda xi: _part_radius(p, shape, xi), thickness,
                                        filled=filled)]
    for end in ("fore", "aft"):
        slen = node.number(f"{end}shoulderlength", default=0.0)
        srad = node.number(f"{end}shoulderradius", default=0.0)
        if slen <= 0 or srad <= 0:
            continue
        st = node.number(f"{end}shoulderthickness", default=thickness)
        x0 = p.x - slen if end == "fore" else p.x + p.length
        items.append(oc.ring(density, x0, slen, srad, max(srad - st, 0.0)))
        if node.boolean(f"{end}shouldercapped"):
            xc = x0 if end == "fore" else x0 + slen - st
            items.append(oc.ring(density, xc, st, max(srad - st, 0.0), 0.0))
    return oc.combine(items)


# ---------------------------------------------------------------------------
# stored simulations
# ---------------------------------------------------------------------------
def _snake(name: str) -> str:
    return re.sub(r"[^0-9a-z]+", "_", name.lower()).strip("_")


def _simulations(root: _Node, state: _State) -> tuple[OrkSimulation, ...]:
    sims_el = root.el.find("simulations")
    if sims_el is None:
        return ()
    out = []
    values = 0
    for k, sim in enumerate(sims_el.findall("simulation"), start=1):
        snode = _Node(sim, f"simulations/simulation[{k}]", state.file)
        name = snode.text("name") or f"Simulation {k}"
        config = sim.findtext("conditions/configid")
        fd = sim.find("flightdata")
        if fd is None:
            continue
        summary = {}
        for key, raw in fd.attrib.items():
            try:
                summary[key] = float(raw)
            except ValueError:
                summary[key] = raw
        branches, events = {}, []
        for b, branch in enumerate(fd.findall("databranch"), start=1):
            bpath = f"{snode.path}/flightdata/databranch[{b}]"
            types = [t.strip() for t in (branch.get("types") or "").split(",")]
            if not types or types == [""]:
                raise InputError("data branch has no types attribute", file=state.file,
                                 key=bpath, expected='types="Time,Altitude,..."')
            rows = []
            for j, dp in enumerate(branch.findall("datapoint"), start=1):
                fields = (dp.text or "").split(",")
                if len(fields) != len(types):
                    raise InputError(f"datapoint has {len(fields)} values for {len(types)} "
                                     "types", file=state.file, key=f"{bpath}/datapoint[{j}]",
                                     expected="one value per name in the branch's types")
                try:
                    rows.append([float(v) for v in fields])
                except ValueError:
                    raise InputError("datapoint holds a value that is not a number",
                                     file=state.file, key=f"{bpath}/datapoint[{j}]") from None
                values += len(fields)
                if values > MAX_DATA_VALUES:
                    raise InputError(f"more than {MAX_DATA_VALUES} stored data values; "
                                     "refusing them", file=state.file, key=bpath)
            columns = [_COLUMNS.get(t, _snake(t)) for t in types]
            frame = pd.DataFrame(rows, columns=columns) if rows else pd.DataFrame(
                columns=columns)
            bname = branch.get("name") or f"branch {b}"
            branches[bname] = frame
            for ev in branch.findall("event"):
                try:
                    events.append((bname, float(ev.get("time", "nan")), ev.get("type", "")))
                except ValueError:
                    pass
        out.append(OrkSimulation(name=name, config_id=config, summary=summary,
                                 branches=branches, events=tuple(events)))
    return tuple(out)


# ---------------------------------------------------------------------------
# motors
# ---------------------------------------------------------------------------
def _norm(text: str) -> str:
    return re.sub(r"[^0-9A-Z]", "", text.upper())


def _find_eng(motor: OrkMotor, motor_dirs: Iterable[str | Path]) -> tuple[Path, str] | None:
    """The first .eng file (sorted, per folder) holding a motor matching the designation."""
    from aerorep.io.eng import read_eng

    want = _norm(motor.designation)
    if not want:
        return None
    for folder in motor_dirs:
        folder = Path(folder)
        if not folder.is_dir():
            continue
        for eng in sorted(folder.glob("*.eng")):
            try:
                text = eng.read_text(encoding="utf-8", errors="replace")
            except OSError:
                continue
            for line in text.splitlines():
                tokens = line.split(";", 1)[0].split()
                if len(tokens) != 7:
                    continue
                name = tokens[0]
                pieces = [_norm(t) for t in re.split(r"[-_]", name)]
                if _norm(name) == want or want in pieces:
                    try:
                        read_eng(eng, designation=name)
                    except MotorFileError:
                        continue
                    return eng, name
    return None


# ---------------------------------------------------------------------------
# the import
# ---------------------------------------------------------------------------
def import_ork(path: str | Path, *, motor_dirs: Sequence[str | Path] = (),
               yaml_dir: str | Path | None = None) -> OrkImport:
    """Import an OpenRocket design as an aerorep vehicle file.

    Parameters
    ----------
    path : str or Path
        The ``.ork`` file (zip, gzip or plain XML; format 1.0 to 1.10).
    motor_dirs : sequence of str or Path
        Folders searched (in order, files sorted by name) for a RASP ``.eng``
        file holding the selected configuration's motor, matched by its
        designation (``C6`` matches ``C6`` and ``C6-5``; ``K650`` matches
        ``1997-K650-PK-21``).
    yaml_dir : str or Path, optional
        Where the vehicle file will be written: the motor path in it is made
        relative to this folder. Absolute when not given.

    Returns
    -------
    OrkImport
        The vehicle file text of the top stage, the warnings, motors, stages,
        stored simulation data and mass checks.

    Raises
    ------
    InputError
        A file that is not an OpenRocket design, hostile or malformed XML, a
        missing required element (named by its XML path).
    """
    try:
        return _import_ork(path, motor_dirs=motor_dirs, yaml_dir=yaml_dir)
    except InputError as exc:
        if exc.file is not None:
            raise
        # a model object (a nose shape, a motor) refused what the design describes
        raise InputError(exc.problem, file=str(path), key=exc.key, line=exc.line,
                         expected=exc.expected) from None
    except (OverflowError, ZeroDivisionError, FloatingPointError) as exc:
        # arithmetic on absurd (but finite) numbers; every number read is bounded, so
        # this is a safety net that names the file instead of a traceback
        raise InputError(f"the design's numbers give an arithmetic error "
                         f"({type(exc).__name__}: {exc}); some dimension or mass is absurd",
                         file=str(path), expected="an .ork file as OpenRocket saved it") \
            from None


def _import_ork(path: str | Path, *, motor_dirs: Sequence[str | Path],
                yaml_dir: str | Path | None) -> OrkImport:
    name = str(path)
    root_el = _parse_xml(read_ork_xml(path), name)
    version = root_el.get("version") or ""
    creator = root_el.get("creator") or ""
    root = _Node(root_el, "openrocket", name)
    m = re.fullmatch(r"(\d+)\.(\d+)(?:\.\d+)?", version.strip())
    early_warnings = []
    if not m:
        raise root.error(f"unknown file-format version {version!r}", expected="1.0 to 1.10")
    if int(m.group(1)) != 1:
        raise root.error(f"file-format version {version} is not 1.x", expected="1.0 to 1.10")
    if int(m.group(2)) > NEWEST_MINOR:
        early_warnings.append(f"file-format version {version} is newer than the newest known "
                              f"(1.{NEWEST_MINOR}); read as 1.{NEWEST_MINOR}")
    rocket_el = root_el.find("rocket")
    if rocket_el is None:
        raise root.error("no <rocket> element", "rocket", "an OpenRocket design")
    config = None
    configs = rocket_el.findall("motorconfiguration")
    for c in configs:
        if c.get("default") == "true":
            config = c.get("configid")
    if config is None and configs:
        config = configs[0].get("configid")
    state = _State(file=name, config=config, warnings=early_warnings)

    parts, stage_nodes = _collect_body(root, state)
    _resolve_radii(parts, state)
    x = 0.0
    for p in parts:
        p.x = x
        x += p.length
    shapes = {}
    for p in parts:
        if p.kind == "bodytube":
            shapes[id(p)] = ("conical", None)
        else:
            what = "nose cone" if p.kind == "nosecone" else "transition"
            big = max(p.r_fore, p.r_aft) - min(p.r_fore, p.r_aft)
            shapes[id(p)] = _shape(p.node, state, what, p.length, big if big > 0 else 1.0)
    body_r_at = _body_radius_function(parts, shapes)

    # -- masses, per stage ----------------------------------------------------------------
    stage_items: dict[int, list[MassItem]] = {i: [] for i in range(len(stage_nodes))}
    for p in parts:
        node = p.node
        own = _body_part_mass(state, p, shapes[id(p)], body_r_at)
        own, note, sub_override = _overrides(node, own, p.x, p.length)
        finish = node.text("finish")
        if finish:
            state.finishes.append(finish.lower())
        if node.el.find("motormount") is not None:
            _motor(state, node, p.stage, p.x, p.length)
        _record(state, node, p.stage, p.x, p.length, own, note, "body")
        index = len(state.components) - 1
        children = node.children()
        inner_r = max(p.r_aft - (node.number("thickness", default=0.0)
                                 if (node.text("thickness") or "").lower() != "filled"
                                 else p.r_aft), 0.0)
        items = [own]
        prev = p.x
        for child in children:
            item, prev = _inner(state, child, p.stage, p.x, p.length, inner_r, children, prev,
                                body_r_at)
            items.append(item)
        total = oc.combine(items)
        if sub_override:
            total = _subtree_override(node, total, p.x, p.length)
            state.components[index] = _replace_note(state.components[index], total)
            # its subcomponents' masses are inside the override: zero them in the list
            stage_items[p.stage].append(total)
        else:
            stage_items[p.stage].append(total)
    stages = []
    for s, (sname, snode) in enumerate(stage_nodes):
        sparts = [p for p in parts if p.stage == s]
        x_fore = sparts[0].x if sparts else 0.0
        length = sum(p.length for p in sparts)
        smass = oc.combine(stage_items[s])
        if snode.has("overridemass") or snode.has("overridecg"):
            if snode.has("overridemass") and not snode.boolean("overridesubcomponentsmass"):
                state.warn(f"stage {sname!r}: its mass override covers only the stage itself "
                           "(which has no mass of its own): ignored")
            smass = _subtree_override(snode, smass, x_fore, length)
            if snode.has("overridemass") and snode.boolean("overridesubcomponentsmass"):
                state.warn(f"stage {sname!r}: mass overridden to {smass.mass:.4g} kg for the "
                           "whole stage (components' own masses replaced, distribution kept)")
        comps = tuple(c for c in state.components if c.stage == s)
        stages.append(OrkStage(index=s, name=sname, x_fore=x_fore, length=length,
                               components=comps, mass=smass))
    stages = tuple(stages)

    simulations = _simulations(root, state)
    motors = [mo for cid, mo in state.all_motors if config is None or cid == config]
    found = None
    top_motors = [mo for mo in motors if mo.stage == 0]
    motor = top_motors[0] if top_motors else None
    if motor is not None and motor_dirs:
        found = _find_eng(motor, motor_dirs)
        if found:
            from dataclasses import replace
            motor = replace(motor, eng_file=found[0], eng_designation=found[1])
    checks = _mass_checks(simulations, stages, motors, configs, state)
    text, dry, notes = _write_yaml(rocket_el, root, state, parts, shapes, stages, motor,
                                   top_motors, simulations, yaml_dir, creator)
    stored = {sim.name: next(iter(sim.branches.values())) for sim in simulations
              if sim.branches}
    stages_text, stages_warnings = None, ()
    if len(stages) > 1:
        stages_text, stages_warnings = _write_stages_yaml(
            text, state, parts, stages, stage_nodes, motors, motor_dirs, yaml_dir)
    return OrkImport(yaml_text=text, warnings=tuple(state.warnings), motor=motor,
                     motors=tuple(motors), config_id=config, stages=stages, stored=stored,
                     simulations=simulations, mass_checks=checks, dry=dry,
                     inertia_notes=notes, version=version, creator=creator,
                     stages_yaml_text=stages_text, stages_warnings=stages_warnings)


def _mass_checks(simulations, stages, motors, configs, state) -> tuple[MassCheck, ...]:
    """Stored lift-off mass and cg against the imported structure (motors excluded)."""
    checks = []
    for sim in simulations:
        if not sim.branches:
            continue
        frame = next(iter(sim.branches.values()))
        if frame.empty or "mass" not in frame or "motor_mass" not in frame:
            continue
        active = None
        for c in configs:
            if c.get("configid") == sim.config_id:
                flags = {}
                for st in c.findall("stage"):
                    number = (st.get("number") or "0").strip()
                    if number.isdigit() and len(number) < 10:  # anything else: not a stage
                        flags[int(number)] = st.get("active", "true") == "true"
                active = [i for i in range(len(stages)) if flags.get(i, True)]
        active = list(range(len(stages))) if active is None else active
        computed = oc.combine(stages[i].mass for i in active)
        row = frame.iloc[0]
        stored_mass = float(row["mass"] - row["motor_mass"])
        stored_cg = None
        sim_motors = [mo for cid, mo in state.all_motors
                      if cid == sim.config_id and mo.stage in active]
        if len(sim_motors) == 1 and sim_motors[0].count == 1 \
                and "x_cg" in frame and stored_mass > 0:
            mo = sim_motors[0]
            x_motor = (mo.x_fore + mo.x_aft) / 2
            stored_cg = float((row["mass"] * row["x_cg"] - row["motor_mass"] * x_motor)
                              / stored_mass)
        checks.append(MassCheck(simulation=sim.name, stored_mass=stored_mass,
                                computed_mass=computed.mass, stored_cg=stored_cg,
                                computed_cg=computed.cg))
    return tuple(checks)


# ---------------------------------------------------------------------------
# the vehicle file
# ---------------------------------------------------------------------------
def _m(value: float) -> str:
    return f"{value:.9g} m"


def _write_yaml(rocket_el, root, state: _State, parts, shapes, stages, motor, top_motors,
                simulations, yaml_dir, creator) -> tuple[str, MassItem, tuple[str, ...]]:
    rname = (rocket_el.findtext("name") or "").strip() or "Imported OpenRocket design"
    top_parts = [p for p in parts if p.stage == 0 and p.length > 0]
    for p in parts:
        if p.length <= 0:
            state.warn(f"{p.kind} {p.node.text('name', '')!r}: zero length, left out of the body")
    for s in stages[1:]:
        state.warn(f"stage {s.index + 1} {s.name!r} ({s.length:.4g} m, {s.mass.mass:.4g} kg "
                   f"without motor) is not in this vehicle file: it holds the top stage "
                   f"{stages[0].name!r} only (multi-stage vehicles come with 'stages:')")
    body = []
    radius = 0.0
    for i, p in enumerate(top_parts):
        shape, param = shapes[id(p)]
        label = f"{p.kind} {p.node.text('name', '')!r}"
        if i == 0:
            if p.kind != "nosecone" or p.r_fore > 0:
                raise p.node.error("the top stage must start with a nose cone",
                                   expected="a nose cone first")
            spec = {"shape": shape}
            if param is not None:
                spec["parameter"] = round(param, 9)
            spec.update(length=_m(p.length), diameter=_m(2 * p.r_aft))
            body.append({"nose": spec})
            radius = p.r_aft
            continue
        if p.kind == "nosecone":
            state.warn(f"{label}: a second (or flipped) nose cone written as a transition")
        if abs(p.r_fore - radius) > 1e-3 * max(radius, 1e-9):
            last = i == len(top_parts) - 1
            if last and p.kind != "bodytube" and p.r_fore < 0.05 * radius:
                state.warn(f"{label}: starts at {2 * p.r_fore:.3g} m diameter behind a "
                           f"{2 * radius:.3g} m body (OpenRocket's base-drag hack); left out of "
                           "the body: aerorep computes base drag itself")
                continue
            if p.kind == "bodytube":
                step = min(p.length / 2, abs(p.r_fore - radius))
                state.warn(f"{label}: a step in diameter from {2 * radius:.4g} m to "
                           f"{2 * p.r_fore:.4g} m, written as a conical transition "
                           f"{step:.3g} m long taken from the front of the tube")
                body.append({"transition": {"length": _m(step),
                                            "aft_diameter": _m(2 * p.r_fore)}})
                body.append({"tube": {"length": _m(p.length - step),
                                      "diameter": _m(2 * p.r_fore)}})
                radius = p.r_fore
                continue
            state.warn(f"{label}: its fore diameter {2 * p.r_fore:.4g} m does not meet the "
                       f"part before it ({2 * radius:.4g} m); written starting from that part")
        if p.kind == "bodytube":
            body.append({"tube": {"length": _m(p.length), "diameter": _m(2 * radius)}})
        else:
            aft = max(p.r_aft, 0.01 * radius)
            spec = {"length": _m(p.length), "aft_diameter": _m(2 * aft)}
            if shape != "conical":
                spec["shape"] = shape
                if param is not None:
                    spec["parameter"] = round(param, 9)
            body.append({"transition": spec})
            radius = aft
    body_length = sum(p.length for p in top_parts)
    # a dropped trailing part shortens the body
    written_length = 0.0
    for item in body:
        (_, spec), = item.items()
        written_length += float(spec["length"].split()[0])
    fins_out = []
    top_fins = [f for f in state.fins if f["stage"] == 0]
    reach = max((f["leading_edge"] + f["root_chord"] for f in top_fins), default=0.0)
    if reach > written_length * (1 + 1e-9):
        extra = reach - written_length
        state.warn(f"fins reach {extra:.4g} m past the aft end of the body; the body is "
                   f"extended by a tube that long (no mass), as the vehicle file needs fins on "
                   "the body")
        body.append({"tube": {"length": _m(extra), "diameter": _m(2 * radius)}})
        written_length = reach
    for f in top_fins:
        fins_out.append({"count": f["count"], "root_chord": _m(f["root_chord"]),
                         "tip_chord": _m(f["tip_chord"]), "span": _m(f["span"]),
                         "sweep": _m(f["sweep"]), "thickness": _m(f["thickness"]),
                         "profile": f["profile"], "leading_edge": _m(f["leading_edge"]),
                         "cant": f"{f['cant']:.6g} deg"})
    # -- mass -----------------------------------------------------------------------------
    notes = ["thin-walled shells and tubes integrated in slices; rings and discs exact",
             "fins as flat plates (pitch: mean over the fins' roll angles)",
             "packed items (parachutes, shock cords, mass components) as solid cylinders of "
             "their packed size",
             "mass overrides scale the component's inertias with its mass"]
    structure = stages[0].mass
    items = [structure]
    case_note = None
    if motor is not None and motor.eng_file is not None:
        from aerorep.io.eng import read_eng
        eng = read_eng(motor.eng_file, designation=motor.eng_designation)
        case = (eng.total_mass or eng.propellant_mass) - eng.propellant_mass
        if case > 0:
            items.append(oc.point_cylinder(case, motor.x_fore, motor.length, motor.diameter / 2))
            notes.append("motor case as a solid cylinder of the motor's size")
        case_note = f"motor case {case:.4g} kg from {motor.eng_file.name}"
    elif motor is not None:
        case = _stored_case_mass(simulations, state.config)
        if case is not None and case > 0:
            n_motors = sum(mo.count for mo in top_motors)
            for mo in top_motors:
                items.append(oc.point_cylinder(case * mo.count / n_motors, mo.x_fore, mo.length,
                                               mo.diameter / 2))
            case_note = (f"motor case(s) {case:.4g} kg: OpenRocket's stored motor mass at the "
                         "end of the simulation")
            share = (f", shared equally by the stage's {n_motors} motors at their positions"
                     if n_motors > 1 else "")
            state.warn(f"dry mass includes the motor case(s) ({case:.4g} kg{share}) taken from "
                       "OpenRocket's stored motor mass after burn-out; check it against the "
                       ".eng file's total minus propellant mass")
        else:
            state.warn("dry mass does not include the motor case (no .eng file and no stored "
                       "simulation to take it from): add it")
    dry = oc.combine(items)
    if dry.mass <= 0:
        raise root.error("the top stage has no mass (every component weighs 0)",
                         expected="components with materials or masses")
    if dry.roll_inertia <= 0 or dry.pitch_inertia <= 0:
        raise root.error("the top stage has no inertia", expected="components with size")
    # -- motor ----------------------------------------------------------------------------
    motor_spec: dict = {}
    motor_comment = []
    if motor is None:
        motor_comment.append("# NO MOTOR in the selected OpenRocket configuration: put a RASP "
                             ".eng file at the path below (or give thrust with burn_time)")
        motor_spec = {"thrust_curve": "motors/MOTOR.eng", "propellant_cg": _m(body_length / 2)}
        state.warn("the selected configuration has no motor in the top stage: the vehicle "
                   "file points at motors/MOTOR.eng, which you must provide")
    else:
        if motor.eng_file is not None:
            eng_path = Path(motor.eng_file).resolve()
            if yaml_dir is not None:
                import os
                eng_path = Path(os.path.relpath(eng_path, Path(yaml_dir).resolve()))
            motor_spec["thrust_curve"] = eng_path.as_posix()
            motor_spec["designation"] = motor.eng_designation
        else:
            safe = re.sub(r"[^0-9A-Za-z._-]+", "_", f"{motor.manufacturer}_{motor.designation}")
            placeholder = f"motors/{safe.strip('_') or 'MOTOR'}.eng"
            motor_spec["thrust_curve"] = placeholder
            motor_comment.append(f"# MOTOR FILE NEEDED: {motor.manufacturer} {motor.designation} "
                                 f"was not found; put its RASP .eng at {placeholder} "
                                 "(relative to this file), e.g. from thrustcurve.org")
            state.warn(f"no .eng file found for motor {motor.manufacturer} {motor.designation}: "
                       f"the vehicle file points at {placeholder}; put the thrust curve there")
        motor_spec["propellant_cg"] = _m((motor.x_fore + motor.x_aft) / 2)
        motor_spec["grain_length"] = _m(motor.length)
        motor_spec["grain_diameter"] = _m(motor.diameter)
        motor_spec["nozzle_exit"] = _m(motor.x_aft)
        if motor.count > 1:
            state.warn(f"motor {motor.designation}: a cluster of {motor.count}; aerorep flies "
                       "one motor: scale the thrust curve and propellant mass by "
                       f"{motor.count}")
        for extra in top_motors[1:]:
            state.warn(f"motor {extra.designation} in {extra.mount} (ignition {extra.ignition}) "
                       "is not in the vehicle file: aerorep flies one motor per stage")
    # -- launch, environment --------------------------------------------------------------
    launch = {"rail_length": "1 m", "elevation": "90 deg"}
    environment: dict = {"atmosphere": "us1976"}
    sim_el = None
    sims_el = root.el.find("simulations")
    if sims_el is not None:
        for s in sims_el.findall("simulation"):
            if s.findtext("conditions/configid") == state.config:
                sim_el = s
                break
        if sim_el is None:
            sim_el = sims_el.find("simulation")
    if sim_el is not None:
        cond = _Node(sim_el.find("conditions") if sim_el.find("conditions") is not None
                     else sim_el, "simulations/simulation/conditions", state.file)
        launch = {
            "rail_length": _m(cond.number("launchrodlength", default=1.0)),
            "elevation": f"{90.0 - abs(cond.number('launchrodangle', default=0.0)):.6g} deg",
            "site_altitude": _m(min(max(cond.number("launchaltitude", default=0.0), -400.0),
                                    8000.0)),
        }
        speed = cond.number("windaverage", default=0.0)
        direction = cond.number("winddirection", default=0.0)
        if speed > 0:
            environment["wind"] = {"speed": f"{min(speed, 100.0):.6g} m/s",
                                   "direction": f"{math.degrees(direction):.6g} deg"}
    finishes = state.finishes or ["normal"]
    common = max(set(finishes), key=finishes.count)
    if len(set(finishes)) > 1:
        state.warn(f"surface finishes differ between parts ({', '.join(sorted(set(finishes)))}); "
                   f"the most common, {common!r}, is used for the whole vehicle")
    roughness = ROUGHNESS.get(common, 60e-6)
    data = {"name": rname}
    desc = f"Imported from {Path(state.file).name} ({creator or 'OpenRocket'})"
    comment = (rocket_el.findtext("comment") or "").strip()
    if comment:
        desc += ": " + comment
    data["description"] = desc[:2000]
    data["body"] = body
    if fins_out:
        data["fins"] = fins_out
    data["surface_roughness"] = f"{roughness * 1e6:.6g} um"
    data["mass"] = {"dry_mass": f"{dry.mass:.6g} kg", "dry_cg": _m(dry.cg),
                    "dry_pitch_inertia": f"{dry.pitch_inertia:.6g} kg m^2",
                    "dry_roll_inertia": f"{dry.roll_inertia:.6g} kg m^2"}
    data["motor"] = motor_spec
    data["launch"] = launch
    data["environment"] = environment

    def dump(obj) -> str:
        return yaml.safe_dump(obj, sort_keys=False, allow_unicode=True, width=100)

    head = [f"# Imported by aerorep from {Path(state.file).name} "
            f"(OpenRocket file format, {creator or 'unknown creator'}).",
            f"# Dry mass: {len(stages[0].components)} components of the top stage"
            + (f", {case_note}" if case_note else "") + ".",
            "# Inertias: " + "; ".join(notes) + "."]
    if state.warnings:
        head.append("# Warnings:")
        head += [f"#  - {w}" for w in state.warnings]
    text = "\n".join(head) + "\n"
    for key in data:
        if key == "motor":
            text += "\n".join(motor_comment) + ("\n" if motor_comment else "")
        text += dump({key: data[key]})
    return text, dry, tuple(notes)


def _stored_case_mass(simulations, config) -> float | None:
    for sim in simulations:
        if sim.config_id != config or not sim.branches:
            continue
        frame = next(iter(sim.branches.values()))
        if "motor_mass" in frame and not frame.empty:
            values = frame["motor_mass"].dropna()
            if not values.empty:
                return float(values.iloc[-1])
    return None


# ---------------------------------------------------------------------------
# the multi-stage vehicle file (``stages:``, aerorep.io.stages_yaml)
# ---------------------------------------------------------------------------
#: OpenRocket's ignition events of an upper stage's motor that aerorep writes as "after
#: the burnout of the stage below" plus that stage's ejection delay (OpenRocket's
#: AUTOMATIC is the ejection charge of the stage below for an upper stage).
_EJECTION_IGNITIONS = ("automatic", "ejection")


def _seconds(text: str | None) -> float | None:
    """A delay in seconds from the file's text, None when not a finite number >= 0."""
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return value if math.isfinite(value) and 0.0 <= value <= 600.0 else None


def _delay(text: str | None, what: str, warn) -> float:
    """A delay [s] of the file: 0 when it gives none; 0 with a warning when its text is not
    a number of seconds from 0 to 600."""
    if text is None or not text.strip():
        return 0.0
    value = _seconds(text)
    if value is None:
        warn(f"{what}: delay {text.strip()!r} is not a number of seconds from 0 to 600; "
             "0 s used")
        return 0.0
    return value


def _stage_separation(snode: _Node, config: str | None, warn=lambda text: None,
                      what: str = "stage separation") -> tuple[str, float]:
    """(event, delay [s]) of a stage's separation in the selected configuration."""
    el = snode.el
    for sc in el.findall("separationconfiguration"):
        if sc.get("configid") == config:
            return ((sc.findtext("separationevent") or "burnout").strip().lower(),
                    _delay(sc.findtext("separationdelay"), what, warn))
    return ((el.findtext("separationevent") or "burnout").strip().lower(),
            _delay(el.findtext("separationdelay"), what, warn))


def _stage_motor_spec(state: _State, motor: OrkMotor | None, sname: str, x_fore: float,
                      length: float, motor_dirs, yaml_dir, warn) -> tuple[dict, MassItem | None]:
    """The ``motor:`` section of one stage and its motor case (None when unknown)."""
    if motor is None:
        warn(f"stage {sname!r} has no motor in the selected configuration: its vehicle-file "
             "entry points at motors/MOTOR.eng, which you must provide")
        return {"thrust_curve": "motors/MOTOR.eng", "propellant_cg": _m(x_fore + length / 2)}, None
    spec: dict = {}
    case = None
    found = _find_eng(motor, motor_dirs) if motor_dirs else None
    if found:
        from aerorep.io.eng import read_eng
        eng_path = Path(found[0]).resolve()
        eng = read_eng(eng_path, designation=found[1])
        mass = (eng.total_mass or eng.propellant_mass) - eng.propellant_mass
        if mass > 0:
            case = oc.point_cylinder(mass, motor.x_fore, motor.length, motor.diameter / 2)
        if yaml_dir is not None:
            import os
            eng_path = Path(os.path.relpath(eng_path, Path(yaml_dir).resolve()))
        spec["thrust_curve"] = eng_path.as_posix()
        spec["designation"] = found[1]
    else:
        safe = re.sub(r"[^0-9A-Za-z._-]+", "_", f"{motor.manufacturer}_{motor.designation}")
        placeholder = f"motors/{safe.strip('_') or 'MOTOR'}.eng"
        spec["thrust_curve"] = placeholder
        warn(f"stage {sname!r}: no .eng file found for motor {motor.manufacturer} "
             f"{motor.designation}: the vehicle file points at {placeholder}; put the thrust "
             "curve there (and add the motor case to the stage's dry mass)")
    spec["propellant_cg"] = _m((motor.x_fore + motor.x_aft) / 2)
    spec["grain_length"] = _m(motor.length)
    spec["grain_diameter"] = _m(motor.diameter)
    spec["nozzle_exit"] = _m(motor.x_aft)
    if motor.count > 1:
        warn(f"stage {sname!r}, motor {motor.designation}: a cluster of {motor.count}; aerorep "
             f"flies one motor: scale the thrust curve and propellant mass by {motor.count}")
    return spec, case


def _stage_body(parts, radius: float, last: bool, label_stage: str, warn) -> tuple[list, float]:
    """Body items of a lower stage, continuing from ``radius`` [m]; and its aft radius."""
    body = []
    for i, p in enumerate(parts):
        label = f"{label_stage}, {p.kind} {p.node.text('name', '')!r}"
        if p.kind == "nosecone":
            warn(f"{label}: a nose cone in a lower stage, written as a transition")
        if abs(p.r_fore - radius) > 1e-3 * max(radius, 1e-9):
            if last and i == len(parts) - 1 and p.kind != "bodytube" \
                    and p.r_fore < 0.05 * radius:
                warn(f"{label}: starts at {2 * p.r_fore:.3g} m diameter behind a "
                     f"{2 * radius:.3g} m body (OpenRocket's base-drag hack); left out of the "
                     "body: aerorep computes base drag itself")
                continue
            if p.kind == "bodytube":
                step = min(p.length / 2, abs(p.r_fore - radius))
                warn(f"{label}: a step in diameter from {2 * radius:.4g} m to "
                     f"{2 * p.r_fore:.4g} m, written as a conical transition {step:.3g} m long "
                     "taken from the front of the tube")
                body.append({"transition": {"length": _m(step), "aft_diameter": _m(2 * p.r_fore)}})
                body.append({"tube": {"length": _m(p.length - step),
                                      "diameter": _m(2 * p.r_fore)}})
                radius = p.r_fore
                continue
            warn(f"{label}: its fore diameter {2 * p.r_fore:.4g} m does not meet the part "
                 f"before it ({2 * radius:.4g} m); written starting from that part")
        if p.kind == "bodytube":
            body.append({"tube": {"length": _m(p.length), "diameter": _m(2 * radius)}})
        else:
            aft = max(p.r_aft, 0.01 * radius)
            body.append({"transition": {"length": _m(p.length), "aft_diameter": _m(2 * aft)}})
            radius = aft
    return body, radius


def _body_length(items) -> float:
    total = 0.0
    for item in items:
        (_, spec), = item.items()
        total += float(spec["length"].split()[0])
    return total


def _write_stages_yaml(text: str, state: _State, parts, stages, stage_nodes, motors,
                       motor_dirs, yaml_dir) -> tuple[str, tuple[str, ...]]:
    """The ``stages:`` vehicle file of a multi-stage design, from the top stage's file.

    Stage 1 is the top stage's vehicle file (body, fins, mass with its motor case,
    motor) as :func:`_write_yaml` wrote it; each lower stage gets its body parts, fins,
    structure mass (plus its motor case when the .eng file is found) and motor, with
    positions from the nose tip of the stack (shifted when the top stage's body was
    written longer or shorter than the design's), and the separation and ignition
    events of the selected configuration.
    """
    warnings: list[str] = []

    def warn(message: str) -> None:
        if message not in warnings:
            warnings.append(message)

    single = yaml.safe_load(text)
    top_body = single["body"]
    shift = _body_length(top_body) - stages[0].length
    if abs(shift) > 1e-9:
        warn(f"the top stage's body is written {shift:+.4g} m longer than in the design: the "
             "lower stages are shifted by that much")
    radius = float(top_body[-1][next(iter(top_body[-1]))].get(
        "diameter", top_body[-1][next(iter(top_body[-1]))].get("aft_diameter")).split()[0]) / 2
    stage_items = [{"name": stages[0].name, "body": top_body}]
    if single.get("fins"):
        stage_items[0]["fins"] = single["fins"]
    stage_items[0]["mass"] = single["mass"]
    stage_items[0]["motor"] = single["motor"]
    n = len(stages)
    seps = [None] + [_stage_separation(stage_nodes[s][1], state.config, warn,
                                       f"stage {s + 1} {stages[s].name!r} separation")
                     for s in range(1, n)]
    stage_motor = [next((mo for mo in motors if mo.stage == s), None) for s in range(n)]
    for s in range(1, n):
        st = stages[s]
        label = f"stage {s + 1} {st.name!r}"
        sparts = [p for p in parts if p.stage == s and p.length > 0]
        if not sparts:
            raise InputError(f"{label} has no body parts", file=state.file,
                             expected="every stage with a body tube")
        body, radius = _stage_body(sparts, radius, s == n - 1, label, warn)
        x_fore = st.x_fore + shift
        x_aft = x_fore + _body_length(body)
        fins = []
        for f in state.fins:
            if f["stage"] != s:
                continue
            le = f["leading_edge"] + shift
            if le + f["root_chord"] > x_aft * (1 + 1e-9):
                if s == n - 1:
                    extra = le + f["root_chord"] - x_aft
                    warn(f"{label}: fins reach {extra:.4g} m past the aft end; the body is "
                         "extended by a tube that long (no mass)")
                    body.append({"tube": {"length": _m(extra), "diameter": _m(2 * radius)}})
                    x_aft += extra
                else:
                    warn(f"{label}: fins reach past the stage's aft end; moved forward to end "
                         "there (a stage's fins stay on its own body)")
                    le = x_aft - f["root_chord"]
            fins.append({"count": f["count"], "root_chord": _m(f["root_chord"]),
                         "tip_chord": _m(f["tip_chord"]), "span": _m(f["span"]),
                         "sweep": _m(f["sweep"]), "thickness": _m(f["thickness"]),
                         "profile": f["profile"], "leading_edge": _m(le),
                         "cant": f"{f['cant']:.6g} deg"})
        motor = stage_motor[s]
        if motor is not None and shift:
            from dataclasses import replace
            motor = replace(motor, x_fore=motor.x_fore + shift, x_aft=motor.x_aft + shift)
        for extra_motor in [mo for mo in motors if mo.stage == s][1:]:
            warn(f"{label}: motor {extra_motor.designation} in {extra_motor.mount} is not in the "
                 "vehicle file: aerorep flies one motor per stage")
        motor_spec, case = _stage_motor_spec(state, motor, st.name, x_fore, x_aft - x_fore,
                                             motor_dirs, yaml_dir, warn)
        structure = MassItem(mass=st.mass.mass, cg=st.mass.cg + shift,
                             pitch_inertia=st.mass.pitch_inertia,
                             roll_inertia=st.mass.roll_inertia)
        dry = oc.combine([structure] + ([case] if case is not None else []))
        if dry.mass <= 0 or dry.pitch_inertia <= 0 or dry.roll_inertia <= 0:
            raise InputError(f"{label} has no mass or no inertia (its components weigh 0)",
                             file=state.file, expected="components with materials or masses")
        cg = min(max(dry.cg, x_fore), x_aft)
        name = st.name
        if name in {it["name"] for it in stage_items}:  # OpenRocket allows a name twice
            name = f"{st.name} (stage {s + 1})"
            warn(f"{label}: renamed {name!r}, another stage has its name")
        item = {"name": name, "body": body}
        if fins:
            item["fins"] = fins
        item["mass"] = {"dry_mass": f"{dry.mass:.6g} kg", "dry_cg": _m(cg),
                        "dry_pitch_inertia": f"{dry.pitch_inertia:.6g} kg m^2",
                        "dry_roll_inertia": f"{dry.roll_inertia:.6g} kg m^2"}
        item["motor"] = motor_spec
        stage_items.append(item)
    # -- events ---------------------------------------------------------------------------
    for s in range(n - 1, 0, -1):
        event, delay = seps[s]
        below = stage_motor[s]
        upper = stage_motor[s - 1]
        label = f"stage {s + 1} {stages[s].name!r}"
        ejection = _seconds(below.delay) if below is not None else None
        ig_event, ig_delay = "burnout", 0.0
        if upper is not None:
            ig_event, _, rest = upper.ignition.partition(" + ")
            ig_event = ig_event.strip().lower()
            ig_delay = _delay(rest.replace(" s", ""), f"stage {s} {stages[s - 1].name!r} "
                              "ignition", warn)
        # ignition of the stage above, after the burnout of this one [s]
        if ig_event == "burnout":
            ignition = ig_delay
        elif ig_event in _EJECTION_IGNITIONS:
            if ejection is None:
                warn(f"stage {s} {stages[s - 1].name!r}: ignites at the ejection charge of the "
                     f"stage below, whose motor has no delay ({below.delay if below else '-'}); "
                     "written as at its burnout")
            ignition = (ejection or 0.0) + ig_delay
        else:
            warn(f"stage {s} {stages[s - 1].name!r}: OpenRocket ignition event {ig_event!r} "
                 "cannot be written: aerorep ignites an upper stage after the stage below; "
                 f"written as {ig_delay:g} s after its burnout")
            ignition = ig_delay
        if event == "burnout":
            separation = delay
        elif event == "ejection":
            separation = (ejection or 0.0) + delay
            if ejection is None:
                warn(f"{label}: separates at its ejection charge, but its motor has no delay; "
                     "written as at burnout")
        elif event == "upperignition":
            separation = ignition + delay
        else:
            warn(f"{label}: OpenRocket separation event {event!r} cannot be written; written "
                 f"as {delay:g} s after its burnout")
            separation = delay
        if ignition < separation - 1e-9 or event == "upperignition":
            if ignition < separation - 1e-9:
                warn(f"stage {s} {stages[s - 1].name!r} ignites {separation - ignition:.3g} s "
                     f"before {label} separates (hot staging): aerorep flies one motor per "
                     "configuration, so it is written to ignite at the separation")
            stage_items[s - 1]["ignition"] = {"after_separation": "0 s"}
        else:
            stage_items[s - 1]["ignition"] = {"after_burnout_of_stage_below":
                                              f"{ignition:.6g} s"}
        stage_items[s]["separation"] = {"after_burnout": f"{separation:.6g} s"}
    bottom = stage_motor[n - 1]
    if bottom is not None and not bottom.ignition.startswith(("automatic", "launch")):
        warn(f"stage {n} {stages[n - 1].name!r}: OpenRocket ignition {bottom.ignition!r} of the "
             "bottom stage; written as at lift-off")
    stage_items[n - 1]["ignition"] = {"at": "liftoff"}
    for s in range(n):
        # keep the keys in reading order: name, body, fins, mass, motor, ignition, separation
        stage_items[s] = {k: stage_items[s][k] for k in
                          ("name", "body", "fins", "mass", "motor", "ignition", "separation")
                          if k in stage_items[s]}
    data = {"name": single["name"], "description": single.get("description", "")}
    data["stages"] = stage_items
    for key in ("surface_roughness", "launch", "environment"):
        if key in single:
            data[key] = single[key]
    kept = [w for w in state.warnings if "not in this vehicle file" not in w
            and "the selected configuration has no motor in the top stage" not in w]
    all_warnings = kept + warnings
    head = [(f"# Imported by aerorep from {Path(state.file).name}: {n} stages, the upper "
             "stage first; positions from the nose tip of the stack."),
            ("# Each stage's dry mass: its own components (with its motor case when the .eng "
             "was found).")]
    if all_warnings:
        head.append("# Warnings:")
        head += [f"#  - {w}" for w in all_warnings]
    out = "\n".join(head) + "\n"
    for key, value in data.items():
        out += yaml.safe_dump({key: value}, sort_keys=False, allow_unicode=True, width=100)
    return out, tuple(warnings)
