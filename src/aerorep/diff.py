"""``aerorep diff``: two revisions of a vehicle side by side.

:func:`diff_vehicles` loads both vehicle files, computes both with
:func:`aerorep.results.compute_results` and compares

* the inputs: the two YAML files as read, key path by key path (old value, new
  value, their lines), and the SHA-256 of every input file (vehicle, motor, drag
  table);
* the results: every number of the two ``summary.json`` dicts
  (:func:`aerorep.report.context.build_context` ``.summary``), flattened to key
  paths such as ``static_margin_at_design_mach_cal.liftoff``, with old, new, delta
  and relative delta; every other value (texts, requirement statuses) where it
  differs. The comparison is generic: a key that a later version adds to the
  summary (apogee, damping ratio, ...) appears without a change here;
* overlaid curves: C_N_alpha(M) and x_np(M), C_D0(M), and, when both results have
  a ``flight``, altitude and static margin against time.

:func:`write_diff_report` writes ``index.html``, ``report.pdf`` and ``diff.json``
atomically (:func:`aerorep.build.write_folder_atomically`); an existing folder is
replaced only if it holds an earlier diff report.
"""

from __future__ import annotations

import json
import math
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

#: The marker file of a diff report folder (see aerorep.build).
MARKER = "diff.json"
#: Summary keys (flattened) that are bookkeeping rather than results: left out of the
#: results tables (the inputs' names and hashes are in the input tables).
BOOKKEEPING = ("aerorep_version", "generated", "input_file", "input_sha256", "input_files")
#: Parts of a flattened key that mark a key result: shown first, in "Key results".
KEY_RESULT_WORDS = ("static_margin", "apogee", "max_mach", "damping", "cd0", "drag",
                    "CN_alpha", "x_np", "liftoff_mass", "rail_exit", "max_dynamic_pressure",
                    "max_q", "requirements")


# ---------------------------------------------------------------------------
# flattening
# ---------------------------------------------------------------------------
def flatten(value: Any, prefix: str = "") -> dict[str, Any]:
    """Nested dicts and lists as ``{"a.b[0].c": leaf}`` (an empty container is a leaf)."""
    out: dict[str, Any] = {}
    if isinstance(value, dict) and value:
        for key, item in value.items():
            out.update(flatten(item, f"{prefix}.{key}" if prefix else str(key)))
    elif isinstance(value, (list, tuple)) and value:
        for i, item in enumerate(value):
            out.update(flatten(item, f"{prefix}[{i}]"))
    else:
        out[prefix] = value
    return out


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _json_value(value: Any) -> Any:
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, (str, int, float, bool)) or value is None:
        return value
    return str(value)


# ---------------------------------------------------------------------------
# the diff (plain data)
# ---------------------------------------------------------------------------
@dataclass(frozen=True, slots=True)
class InputChange:
    key: str
    change: str          # "changed", "added" or "removed"
    old: Any
    new: Any
    old_line: int | None
    new_line: int | None


@dataclass(frozen=True, slots=True)
class ResultDelta:
    key: str
    old: float | None
    new: float | None

    @property
    def delta(self) -> float | None:
        if self.old is None or self.new is None:
            return None
        return self.new - self.old

    @property
    def relative(self) -> float | None:
        d = self.delta
        if d is None or self.old == 0 or not math.isfinite(self.old):
            return None
        return d / abs(self.old)


@dataclass(frozen=True, eq=False)
class VehicleDiff:
    """Both revisions, their input changes and their results side by side."""

    old_path: Path
    new_path: Path
    old_results: Any
    new_results: Any
    old_summary: dict
    new_summary: dict
    input_changes: tuple[InputChange, ...]
    input_files: tuple[dict, ...]
    deltas: tuple[ResultDelta, ...]
    text_changes: tuple[tuple[str, Any, Any], ...]
    generated: str = ""
    data: dict = field(default_factory=dict)

    def delta(self, key: str) -> ResultDelta:
        for d in self.deltas:
            if d.key == key:
                return d
        raise KeyError(f"no numeric result {key!r} in either summary")

    @property
    def key_deltas(self) -> tuple[ResultDelta, ...]:
        return tuple(d for d in self.deltas
                     if any(w.lower() in d.key.lower() for w in KEY_RESULT_WORDS))


def input_changes(old_path: Path, new_path: Path) -> tuple[InputChange, ...]:
    """The two vehicle files as read (YAML values, not converted), key by key."""
    from aerorep.io.yaml_source import Reader, read_yaml

    old_data, old_lines, _, _ = read_yaml(Path(old_path))
    new_data, new_lines, _, _ = read_yaml(Path(new_path))
    old_lines = {Reader.key_path(k): v for k, v in old_lines.items()}
    new_lines = {Reader.key_path(k): v for k, v in new_lines.items()}
    old_flat, new_flat = flatten(old_data), flatten(new_data)
    out = []
    for key in list(old_flat) + [k for k in new_flat if k not in old_flat]:
        if key not in new_flat:
            out.append(InputChange(key, "removed", old_flat[key], None, old_lines.get(key), None))
        elif key not in old_flat:
            out.append(InputChange(key, "added", None, new_flat[key], None, new_lines.get(key)))
        elif old_flat[key] != new_flat[key] or type(old_flat[key]) is not type(new_flat[key]):
            out.append(InputChange(key, "changed", old_flat[key], new_flat[key],
                                   old_lines.get(key), new_lines.get(key)))
    return tuple(out)


def _file_hashes(old: list[dict], new: list[dict]) -> tuple[dict, ...]:
    old_by = {f["file"]: f["sha256"] for f in old}
    new_by = {f["file"]: f["sha256"] for f in new}
    # the vehicle files by role (their names may differ), the others by name
    rows = [{"file": f"{old[0]['file']} → {new[0]['file']}", "role": "vehicle file",
             "old_sha256": old[0]["sha256"], "new_sha256": new[0]["sha256"]}]
    names = [f["file"] for f in old[1:]] + [f["file"] for f in new[1:]
                                            if f["file"] not in old_by]
    for name in dict.fromkeys(names):
        rows.append({"file": name, "role": "input", "old_sha256": old_by.get(name),
                     "new_sha256": new_by.get(name)})
    for row in rows:
        row["changed"] = row["old_sha256"] != row["new_sha256"]
    return tuple(rows)


def compare_summaries(old: dict, new: dict):
    """Numbers of the two summaries side by side, and the other values that differ."""
    old_flat = {k: v for k, v in flatten(old).items() if k.split(".")[0].split("[")[0]
                not in BOOKKEEPING}
    new_flat = {k: v for k, v in flatten(new).items() if k.split(".")[0].split("[")[0]
                not in BOOKKEEPING}
    deltas, texts = [], []
    for key in list(old_flat) + [k for k in new_flat if k not in old_flat]:
        a, b = old_flat.get(key), new_flat.get(key)
        numbers = (_is_number(a) or _is_number(b)) and all(v is None or _is_number(v)
                                                           for v in (a, b))
        if numbers:  # a number on one side at least, and nothing else on the other
            deltas.append(ResultDelta(key, None if a is None else float(a),
                                      None if b is None else float(b)))
            continue
        if a != b:
            texts.append((key, a, b))
    return tuple(deltas), tuple(texts)


def diff_vehicles(old_path: str | Path, new_path: str | Path, *,
                  progress: Callable[[str], None] | None = None, timestamp=None) -> VehicleDiff:
    """Load, compute and compare two vehicle files (nothing written).

    Raises
    ------
    InputError
        Either file is wrong (the message names it).
    """
    from aerorep.io.vehicle_yaml import load_vehicle
    from aerorep.report.context import build_context, build_timestamp
    from aerorep.results import compute_results

    say = progress or (lambda message: None)
    old_path, new_path = Path(old_path), Path(new_path)
    say(f"reading {old_path} and {new_path}")
    old_vehicle = load_vehicle(old_path)
    new_vehicle = load_vehicle(new_path)
    timestamp = timestamp or build_timestamp()
    say(f"computing {old_path.name}")
    old_results = compute_results(old_vehicle)
    old_summary = build_context(old_results, timestamp=timestamp).summary
    say(f"computing {new_path.name}")
    new_results = compute_results(new_vehicle)
    new_summary = build_context(new_results, timestamp=timestamp).summary
    deltas, texts = compare_summaries(old_summary, new_summary)
    return VehicleDiff(
        old_path=old_path, new_path=new_path, old_results=old_results, new_results=new_results,
        old_summary=old_summary, new_summary=new_summary,
        input_changes=input_changes(old_path, new_path),
        input_files=_file_hashes(old_summary["input_files"], new_summary["input_files"]),
        deltas=deltas, text_changes=texts, generated=timestamp.strftime("%Y-%m-%d %H:%M UTC"))


def diff_json(diff: VehicleDiff) -> dict:
    """The machine-readable ``diff.json``."""
    from aerorep import __version__

    def side(path: Path, summary: dict) -> dict:
        return {"file": str(path), "vehicle": summary.get("vehicle"),
                "revision": summary.get("revision"), "input_sha256": summary.get("input_sha256")}

    return {
        "aerorep_version": __version__,
        "generated": diff.generated,
        "old": side(diff.old_path, diff.old_summary),
        "new": side(diff.new_path, diff.new_summary),
        "identical_inputs": not diff.input_changes
        and not any(f["changed"] for f in diff.input_files[1:]),
        "input_changes": [{"key": c.key, "change": c.change, "old": _json_value(c.old),
                           "new": _json_value(c.new), "old_line": c.old_line,
                           "new_line": c.new_line} for c in diff.input_changes],
        "input_files": list(diff.input_files),
        "results": [{"key": d.key, "old": _json_value(d.old), "new": _json_value(d.new),
                     "delta": _json_value(d.delta), "relative_delta": _json_value(d.relative)}
                    for d in diff.deltas],
        "other_changes": [{"key": k, "old": _json_value(a), "new": _json_value(b)}
                          for k, a, b in diff.text_changes],
    }


# ---------------------------------------------------------------------------
# the report's content (plain data for templates/diff.html.j2)
# ---------------------------------------------------------------------------
@dataclass(frozen=True, slots=True, kw_only=True)
class DiffContext:
    title: str
    generated: str
    version: str
    old_name: str
    new_name: str
    files: Any          # Table
    inputs: Any         # Table
    key_results: Any    # Table
    requirements: Any   # Table or None
    figures: tuple
    all_results: Any    # Table
    other_changes: Any  # Table or None
    old_text: str
    new_text: str
    old_file: str
    new_file: str


def _text(value: Any) -> str:
    from aerorep.report.context_types import fmt

    if value is None:
        return "—"
    if _is_number(value):
        return fmt(float(value), 6)
    return str(value)


def _delta_rows(deltas) -> tuple[tuple[str, ...], ...]:
    rows = []
    for d in deltas:
        delta = d.delta
        rel = d.relative
        rows.append((d.key, _text(d.old), _text(d.new),
                     "—" if delta is None else ("0" if delta == 0 else f"{delta:+.4g}"),
                     "—" if rel is None else ("0" if rel == 0 else f"{100 * rel:+.2f} %")))
    return tuple(rows)


def _curves(results, label: str, group: int, dashed: bool):
    from aerorep.report.validation_figures import Curve

    slopes = results.coefficients.slopes()
    mach = slopes["mach"].to_numpy(float)
    out = {"cna": [Curve(label, mach, slopes["CN_alpha"].to_numpy(float), group=group,
                         dashed=dashed)],
           "xnp": [Curve(label, mach, slopes["x_np"].to_numpy(float), group=group,
                         dashed=dashed)]}
    if results.drag is not None:
        out["cd0"] = [Curve(f"{label}, power off", results.drag.mach,
                            results.drag.power_off.frame["CD0"].to_numpy(float), group=group,
                            dashed=dashed)]
        if results.vehicle.drag is not None:
            out["cd0"].append(Curve(f"{label}, vehicle file's law", results.drag.mach,
                                    results.vehicle.drag.cd_at(results.drag.mach), group=group,
                                    dashed=not dashed))
    flight = getattr(results, "flight", None)
    frame = getattr(flight, "frame", None)
    if frame is not None and {"time", "altitude", "static_margin"} <= set(frame.columns):
        out["altitude"] = [Curve(label, frame["time"], frame["altitude"], group=group,
                                 dashed=dashed)]
        out["margin"] = [Curve(label, frame["time"], frame["static_margin"], group=group,
                               dashed=dashed)]
    return out


def diff_figures(diff: VehicleDiff) -> tuple:
    """Overlaid curves of the two revisions (FigureData)."""
    from aerorep.report.context_types import FigureData
    from aerorep.report.figures import to_svg
    from aerorep.report.validation_figures import panels_figure

    old = _curves(diff.old_results, f"old ({diff.old_path.name})", 0, False)
    new = _curves(diff.new_results, f"new ({diff.new_path.name})", 1, True)
    figs = [FigureData("diff-normal-force",
                       "C_N_alpha and the neutral point x_np against Mach number (alpha → 0), "
                       "old solid, new dashed",
                       to_svg(panels_figure([("C_N_alpha [1/rad]", old["cna"] + new["cna"]),
                                             ("x_np [m from the nose tip]",
                                              old["xnp"] + new["xnp"])],
                                            xlabel="Mach number")))]
    if "cd0" in old and "cd0" in new:
        figs.append(FigureData("diff-drag", "Zero-lift drag coefficient C_D0 against Mach "
                                            "number (build-up, power off), old solid, new dashed",
                               to_svg(panels_figure([("C_D0 [-]", old["cd0"] + new["cd0"])],
                                                    xlabel="Mach number"))))
    if "altitude" in old and "altitude" in new:
        figs.append(FigureData("diff-flight", "Altitude and static margin against time, "
                                              "old solid, new dashed",
                               to_svg(panels_figure(
                                   [("altitude above the site [m]",
                                     old["altitude"] + new["altitude"]),
                                    ("static margin [calibres]", old["margin"] + new["margin"])],
                                   xlabel="time [s]"))))
    return tuple(figs)


def build_diff_context(diff: VehicleDiff) -> DiffContext:
    from aerorep import __version__
    from aerorep.report.context_types import Table

    files = Table("Input files and their SHA-256", ("file", "old SHA-256", "new SHA-256",
                                                   "changed"),
                  tuple((f["file"], f["old_sha256"] or "—", f["new_sha256"] or "—",
                         "yes" if f["changed"] else "no") for f in diff.input_files))
    inputs = Table(f"What changed in the vehicle file, key by key, as written "
                   f"({len(diff.input_changes)} changes)",
                   ("key", "change", "old", "new", "line old / new"),
                   tuple((c.key, c.change, _text(c.old), _text(c.new),
                          f"{c.old_line or '—'} / {c.new_line or '—'}")
                         for c in diff.input_changes))
    header = ("result", "old", "new", "delta", "relative")
    key_results = Table("Key results side by side (summary.json keys, units in the names)",
                        header, _delta_rows(diff.key_deltas))
    all_results = Table("Every number of summary.json side by side", header,
                        _delta_rows(diff.deltas))
    req = []
    old_flat, new_flat = flatten(diff.old_summary), flatten(diff.new_summary)
    for key in list(old_flat) + [k for k in new_flat if k not in old_flat]:
        if key.startswith("requirements.") and key.endswith(".status"):
            req.append((key.split(".")[1], _text(old_flat.get(key)), _text(new_flat.get(key))))
    requirements = Table("Requirement checks of the two revisions", ("requirement", "old", "new"),
                         tuple(req)) if req else None
    others = [(k, _text(a), _text(b)) for k, a, b in diff.text_changes
              if not (k.startswith("requirements.") and k.endswith(".status"))]
    other_changes = Table("Other values of summary.json that differ", ("key", "old", "new"),
                          tuple(others)) if others else None
    return DiffContext(
        title=f"{diff.old_summary['vehicle']} → {diff.new_summary['vehicle']}: revision diff",
        generated=diff.generated, version=__version__,
        old_name=f"{diff.old_summary['vehicle']} (revision {diff.old_summary.get('revision') or '—'})",
        new_name=f"{diff.new_summary['vehicle']} (revision {diff.new_summary.get('revision') or '—'})",
        files=files, inputs=inputs, key_results=key_results, requirements=requirements,
        figures=diff_figures(diff), all_results=all_results, other_changes=other_changes,
        old_text=diff.old_results.vehicle.source_text, new_text=diff.new_results.vehicle.source_text,
        old_file=str(diff.old_path), new_file=str(diff.new_path))


def render_diff_html(diff: VehicleDiff) -> str:
    from aerorep.report import templates_dir
    from aerorep.report.render import _environment

    css = (templates_dir() / "report.css").read_text(encoding="utf-8")
    return _environment().get_template("diff.html.j2").render(ctx=build_diff_context(diff),
                                                              css=css)


def default_output_dir(old_path: Path, new_path: Path) -> Path:
    """``reports/diff-<old stem>-vs-<new stem>/``."""
    from aerorep.build import _slug

    return Path("reports") / f"diff-{_slug(Path(old_path).stem)}-vs-{_slug(Path(new_path).stem)}"


def write_diff_report(old_path: str | Path, new_path: str | Path, out: str | Path | None = None,
                      *, pdf: bool = True,
                      progress: Callable[[str], None] | None = None) -> VehicleDiff:
    """Compare two vehicle files and write the diff report folder.

    Parameters
    ----------
    old_path, new_path : path
        The two vehicle files (.yaml).
    out : path, optional
        Default ``reports/diff-<old>-vs-<new>/``; an existing folder is replaced only if
        it is empty or holds an earlier diff report.
    pdf : bool
        Also render ``report.pdf``.

    Returns
    -------
    VehicleDiff
        With ``data`` (the content of ``diff.json``) set.
    """
    from dataclasses import replace

    from aerorep.build import _check_destination, write_folder_atomically
    from aerorep.report.pdf import render_pdf

    say = progress or (lambda message: None)
    out = Path(out) if out is not None else default_output_dir(Path(old_path), Path(new_path))
    _check_destination(out, MARKER)
    diff = diff_vehicles(old_path, new_path, progress=say)
    data = diff_json(diff)
    say("drawing figures")
    html = render_diff_html(diff)
    files = {"index.html": html.encode("utf-8"),
             MARKER: (json.dumps(data, indent=1, allow_nan=False) + "\n").encode()}
    if pdf:
        say("rendering PDF")
        files["report.pdf"] = render_pdf(html)
    write_folder_atomically(out, files)
    return replace(diff, data=data)


# ---------------------------------------------------------------------------
# command line
# ---------------------------------------------------------------------------
def add_diff_parser(subparsers, common) -> None:
    """The ``aerorep diff`` sub-command (``subparsers`` of the main parser)."""
    p = subparsers.add_parser(
        "diff", parents=[common], help="compare two revisions of a vehicle file",
        description="Compute two vehicle files and write a comparison report: what changed "
                    "in the inputs, the key results side by side with their deltas, and "
                    "overlaid plots (index.html, report.pdf, diff.json).")
    p.add_argument("old", type=Path, help="the earlier vehicle file (.yaml)")
    p.add_argument("new", type=Path, help="the later vehicle file (.yaml)")
    p.add_argument("-o", "--output", type=Path, default=None,
                   help="report folder (default: reports/diff-<old>-vs-<new>/)")
    p.add_argument("--no-pdf", action="store_true", help="write the HTML and JSON only")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress messages on stderr")
    p.set_defaults(func=cli_diff)


def cli_diff(args) -> int:
    """Run ``aerorep diff``; returns the exit code (0)."""
    start = time.monotonic()

    def say(message: str) -> None:
        if not getattr(args, "quiet", False):
            print(f"[{time.monotonic() - start:6.1f} s] {message}", file=sys.stderr, flush=True)

    out = Path(args.output) if args.output is not None else default_output_dir(args.old, args.new)
    diff = write_diff_report(args.old, args.new, out, pdf=not args.no_pdf, progress=say)
    say(f"wrote {out}/ ({len(diff.input_changes)} input changes)")
    print(str(out))
    return 0
