"""Report figures: each function takes plain data and returns a matplotlib Figure.

No physics here, and no file I/O: :func:`to_svg` turns a figure into an SVG
string for the self-contained HTML and the PDF.
"""

from __future__ import annotations

import contextlib
import functools
import io
import math
import re
import xml.etree.ElementTree as ET
from collections.abc import Callable, Iterator
from typing import Any
from xml.sax.saxutils import escape, quoteattr

import matplotlib as mpl
import numpy as np
from matplotlib.figure import (
    Figure,  # a Figure without pyplot: no backend is chosen or changed
)
from matplotlib.patches import Circle, Wedge
from matplotlib.ticker import Formatter

STYLE = {
    "svg.fonttype": "none",  # text stays text: smaller, searchable, same fonts as the page
    "svg.hashsalt": "aerorep",  # stable ids, so the same inputs give the same SVG
    "savefig.bbox": "standard",  # the figure's own size, whatever a user's matplotlibrc says:
    # the PDF is laid out with a placeholder of that size (aerorep.report.pdf)
    "font.size": 8.5,
    "axes.titlesize": 9,
    "axes.labelsize": 8.5,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "lines.linewidth": 1.4,
    "font.family": "DejaVu Sans",
}
PAGE_WIDTH_IN = 6.7
BODY_COLOUR = "#4a6f8a"
FIN_COLOUR = "#8aa9c1"


#: Most points a plotted line keeps: beyond this, lines are thinned evenly (the figure does
#: not change to the eye, the SVG stays small and the PDF renders fast).
MAX_LINE_POINTS = 500


def _thin(x, *ys, n: int = MAX_LINE_POINTS):
    """Every k-th point of x and ys (and the last one) so that at most ~n remain."""
    x = np.asarray(x)
    if x.size <= n:
        return (x,) + tuple(np.asarray(y) for y in ys)
    index = np.unique(np.r_[np.arange(0, x.size, int(math.ceil(x.size / n))), x.size - 1])
    return (x[index],) + tuple(np.asarray(y)[index] for y in ys)


_SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


class _PowerOfTen(Formatter):
    """Log-axis tick labels as plain text, 10³ or 0.5: matplotlib's default writes them in
    mathtext, whose first use in a process costs about 0.3 s. Minor ticks are labelled
    (as %g) only when the axis spans less than a decade, as the default does."""

    def __init__(self, minor: bool = False) -> None:
        self.minor = minor

    def __call__(self, x, pos=None) -> str:
        if not x > 0:
            return ""
        exponent = math.log10(x)
        if self.minor:
            lo, hi = sorted(self.axis.get_view_interval())
            spans_decade = lo > 0 and math.log10(hi / lo) >= 1.0
            return "" if spans_decade else f"{x:.3g}"
        if abs(exponent - round(exponent)) < 1e-9:
            return "10" + str(round(exponent)).translate(_SUPERSCRIPT)
        return f"{x:.3g}"


def log_axis(axis) -> None:
    """Give a log-scale axis (``ax.xaxis``/``ax.yaxis``) :class:`_PowerOfTen` labels."""
    axis.set_major_formatter(_PowerOfTen())
    axis.set_minor_formatter(_PowerOfTen(minor=True))


def in_report_style(function: Callable[..., Figure]) -> Callable[..., Figure]:
    """Decorator of a figure function: the whole drawing runs in the report's :data:`STYLE`.

    matplotlib reads its rcParams as each artist is made (axes, ticks, grid, lines, text,
    legends), so making only the Figure inside the style would leave the rest at the
    defaults, or at a user's matplotlibrc.
    """
    @functools.wraps(function)
    def styled(*args, **kwargs):
        with mpl.rc_context(STYLE):
            return function(*args, **kwargs)
    return styled


def _figure(height: float, width: float = PAGE_WIDTH_IN) -> Figure:
    """An empty figure of the page's width (inside an :func:`in_report_style` function)."""
    return Figure(figsize=(width, height), layout="constrained")


class PendingFigure:
    """A figure handed to :func:`to_svg` inside :func:`drawn_later`: drawn by :func:`draw`."""

    __slots__ = ("figure",)

    def __init__(self, figure: Figure) -> None:
        self.figure = figure

    def __str__(self) -> str:
        raise RuntimeError("internal error: a figure of the report was never drawn")

    @property
    def size_pt(self) -> tuple[float, float]:
        """Width and height [pt] of the figure, as its SVG's ``viewBox`` will give them."""
        width, height = self.figure.get_size_inches() * 72.0
        return float(width), float(height)


_pending: list[PendingFigure] | None = None  # collecting, inside drawn_later()


@contextlib.contextmanager
def drawn_later() -> Iterator[list[PendingFigure]]:
    """Inside, :func:`to_svg` returns a :class:`PendingFigure` and collects it in the list
    yielded, for :func:`draw` to draw them all at once (in parallel where allowed)."""
    global _pending
    previous, _pending = _pending, []
    try:
        yield _pending
    finally:
        _pending = previous


def draw(pending: list[PendingFigure], each: Callable[[PendingFigure, str], Any] | None = None,
         ) -> dict[int, str]:
    """The SVG of each pending figure, by ``id()`` of its :class:`PendingFigure`.

    With ``each``, this process draws them in the order given and calls ``each(figure,
    svg)`` as each is done (a build sends them to the PDF's process, which draws its pages
    meanwhile). Without, inside :func:`aerorep.parallel.lanes` a forked child draws about
    half of them (split by their number of axes, which is most of the cost) while this
    process draws the rest.
    """
    from aerorep import parallel

    if each is not None:
        drawn = {}
        for p in pending:
            drawn[id(p)] = _svg_text(p.figure)
            each(p, drawn[id(p)])
        return drawn
    if not pending:
        return {}
    if not parallel.parallel() or len(pending) < 2:
        return {id(p): _svg_text(p.figure) for p in pending}
    here: list[PendingFigure] = []
    there: list[PendingFigure] = []
    load = [0, 0]
    for p in sorted(pending, key=lambda p: -len(p.figure.axes)):
        side = 0 if load[0] <= load[1] else 1
        (here, there)[side].append(p)
        load[side] += max(1, len(p.figure.axes))
    child = parallel.in_background(_svg_texts, there)
    drawn = {id(p): _svg_text(p.figure) for p in here}
    drawn.update(zip((id(p) for p in there), child.result()))
    return drawn


def _svg_texts(pending: list[PendingFigure]) -> list[str]:
    """The SVG of each pending figure, in order (a worker's share of :func:`draw`)."""
    return [_svg_text(p.figure) for p in pending]


def to_svg(fig: Figure) -> str:
    """The figure as an inline SVG element (no XML prologue, scalable width); inside
    :func:`drawn_later`, a :class:`PendingFigure` to be drawn by :func:`draw`."""
    if _pending is not None:
        pending = PendingFigure(fig)
        _pending.append(pending)
        return pending  # type: ignore[return-value]  # replaced by its SVG before rendering
    return _svg_text(fig)


def _svg_text(fig: Figure) -> str:
    buf = io.StringIO()
    with mpl.rc_context(STYLE):
        fig.savefig(buf, format="svg", metadata={"Date": None, "Creator": None})
    svg = buf.getvalue()
    svg = svg[svg.index("<svg"):]
    # let CSS size the figure: keep the viewBox, drop the fixed width/height
    svg = re.sub(r'<svg([^>]*?) width="[^"]*" height="[^"]*"', r'<svg\1', svg, count=1)
    return simplified_svg(svg)


_SVG = "{http://www.w3.org/2000/svg}"
_XLINK = "{http://www.w3.org/1999/xlink}"
_XML = "{http://www.w3.org/XML/1998/namespace}"


#: matplotlib's one style rule, which :func:`simplified_svg` sets on the root instead.
_MATPLOTLIB_RULE = re.compile(r"\s*\*\s*\{\s*stroke-linejoin:\s*round;\s*stroke-linecap:\s*butt\s*\}\s*")

#: ``style`` properties written as presentation attributes (SVG 1.1's, those matplotlib
#: writes); any other (say, the ``font`` shorthand of matplotlib before 3.10) stays in
#: ``style``.
_PRESENTATION = frozenset({
    "clip-path", "clip-rule", "color", "dominant-baseline", "fill", "fill-opacity",
    "fill-rule", "font-family", "font-size", "font-style", "font-weight", "opacity",
    "stroke", "stroke-dasharray", "stroke-dashoffset", "stroke-linecap", "stroke-linejoin",
    "stroke-miterlimit", "stroke-opacity", "stroke-width", "text-anchor", "visibility"})


class _AsItIs(Exception):
    """The SVG has something :func:`simplified_svg` does not know: it is kept as it is."""


def simplified_svg(svg: str) -> str:
    """matplotlib's SVG drawn the same with fewer, plainer nodes: without its metadata and
    its one style rule (``*{stroke-linejoin: round; stroke-linecap: butt}``, set on the root
    instead, where both are inherited), without the ids nothing refers to (which repeat
    from one figure to the next on the page), with the ``style`` properties that are
    presentation attributes as attributes, and without the ``<g>`` that only group.
    WeasyPrint draws the result 10 to 15 % faster (it runs a CSS parse for every ``style``
    and a cascade for every node) to the same pixels (tested); a browser draws it alike.
    An SVG with anything else (another style rule, another namespace, text that is not
    XML) is returned as it is."""
    try:
        root = ET.fromstring(svg)
        referenced = set(re.findall(r'(?:href="#|url\(#)([^")]+)', svg))
        _simplify(root, referenced)
        root.set("stroke-linejoin", "round")
        root.set("stroke-linecap", "butt")
        out: list[str] = []
        _write(root, out, namespaces=f' xmlns="{_SVG[1:-1]}" xmlns:xlink="{_XLINK[1:-1]}"')
    except (ET.ParseError, _AsItIs):
        return svg
    return "".join(out)


def _name(name: str) -> str:
    """An element's or attribute's name as written: the SVG namespace implied, xlink's and
    xml's as their prefixes."""
    if not name.startswith("{"):
        return name
    for uri, prefix in ((_SVG, ""), (_XLINK, "xlink:"), (_XML, "xml:")):
        if name.startswith(uri):
            return prefix + name[len(uri):]
    raise _AsItIs(name)


def _write(element: ET.Element, out: list[str], namespaces: str = "") -> None:
    """``element`` as SVG text, with the two namespaces matplotlib uses as its prefixes
    (not ElementTree's serializer, whose prefixes are process-wide state that other
    libraries change)."""
    tag = _name(element.tag)
    attributes = "".join(
        f' {_name(name)}={quoteattr(value)}' for name, value in element.attrib.items())
    out.append(f"<{tag}{namespaces}{attributes}")
    if element.text or len(element):
        out.append(">" + escape(element.text or ""))
        for child in element:
            _write(child, out)
        out.append(f"</{tag}>")
    else:
        out.append("/>")
    out.append(escape(element.tail or ""))


def _simplify(element: ET.Element, referenced: set[str]) -> None:
    children = []
    in_text = element.tag.removeprefix(_SVG) == "text"
    for child in element:
        tag = child.tag.removeprefix(_SVG)
        if tag == "metadata":
            continue
        if tag == "style":
            if not _MATPLOTLIB_RULE.fullmatch(child.text or ""):
                raise _AsItIs("a style rule other than matplotlib's")
            continue
        _simplify(child, referenced)
        if not in_text:
            child.tail = "\n"  # the indentation between elements, which nothing reads
        if tag == "defs" and len(child) == 0:
            continue
        if child.get("id") is not None and child.get("id") not in referenced:
            del child.attrib["id"]
        style = child.attrib.pop("style", None)
        if style:
            kept = []
            for declaration in style.split(";"):
                name, colon, value = declaration.partition(":")
                if colon and name.strip() in _PRESENTATION and name.strip() not in child.attrib:
                    child.set(name.strip(), value.strip())
                elif declaration.strip():
                    kept.append(declaration.strip())
            if kept:
                child.set("style", "; ".join(kept))
        if tag == "g" and not child.attrib:
            children.extend(child)  # a group that only groups: its children in its place
        else:
            children.append(child)
    element[:] = children


def _cg_symbol(ax, x: float, y: float, size: float, colour: str) -> None:
    """The usual centre-of-gravity symbol: a circle with two filled quadrants."""
    ax.add_patch(Circle((x, y), size, facecolor="white", edgecolor=colour, lw=1.0, zorder=5))
    for start in (0, 180):
        ax.add_patch(Wedge((x, y), size, start, start + 90, facecolor=colour, edgecolor=colour,
                           lw=0.5, zorder=6))


def _cp_symbol(ax, x: float, y: float, size: float, colour: str) -> None:
    """The usual centre-of-pressure symbol: a circle with a dot."""
    ax.add_patch(Circle((x, y), size, facecolor="white", edgecolor=colour, lw=1.2, zorder=5))
    ax.add_patch(Circle((x, y), size * 0.28, facecolor=colour, edgecolor=colour, zorder=6))


@in_report_style
def side_view(profile_x, profile_r, fin_panels, markers, length: float) -> Figure:
    """To-scale side view of the vehicle.

    Parameters
    ----------
    profile_x, profile_r : array
        Body outline: position from the nose tip [m] and radius [m].
    fin_panels : list of (x, y, in_plane)
        Fin panel outlines projected on the drawing plane [m]; ``in_plane``
        panels are drawn solid, the others lighter.
    markers : list of (label, x, colour)
        Points on the axis to mark with the cg symbol [m].
    length : float
        Body length [m], for the scale and limits.
    """
    x = np.asarray(profile_x)
    r = np.asarray(profile_r)
    r_max = max(float(np.max(r)), 1e-9)
    span_max = max([float(np.max(np.abs(p[1]))) for p in fin_panels] + [r_max])
    aspect_height = max(1.5, min(3.4, PAGE_WIDTH_IN * 3.2 * span_max / length + 0.9))
    fig = _figure(aspect_height)
    ax = fig.add_subplot()
    ax.fill_between(x, -r, r, color=BODY_COLOUR, alpha=0.25, lw=0)
    ax.plot(x, r, color=BODY_COLOUR, lw=1.2)
    ax.plot(x, -r, color=BODY_COLOUR, lw=1.2)
    ax.plot([x[-1], x[-1]], [-r[-1], r[-1]], color=BODY_COLOUR, lw=1.2)
    for px, py, in_plane in fin_panels:
        ax.fill(px, py, facecolor=FIN_COLOUR, alpha=0.9 if in_plane else 0.35,
                edgecolor=BODY_COLOUR, lw=0.9 if in_plane else 0.5)
    ax.axhline(0.0, color="0.5", lw=0.6, ls=(0, (8, 3, 2, 3)))
    size = 0.55 * r_max
    ordered = sorted(markers, key=lambda m: m[1])
    for i, (label, xm, colour) in enumerate(ordered):
        if label.startswith("cp"):
            _cp_symbol(ax, xm, 0.0, size, colour)
        else:
            _cg_symbol(ax, xm, 0.0, size, colour)
        # vertical leaders to the label's top corner; the first label reads leftwards, the
        # others rightwards, the rightmost in the top row and each one further left a row
        # lower, so that no leader crosses another label
        left = i == 0 and len(ordered) > 1
        level = 0 if left else len(ordered) - 1 - i
        ax.annotate(label, (xm, -size), xytext=(xm, -span_max * (1.2 + 0.32 * level)),
                    ha="right" if left else "left", va="top", fontsize=7.5, color=colour,
                    arrowprops={"arrowstyle": "-", "color": colour, "lw": 0.6,
                                "relpos": (1.0, 1.0) if left else (0.0, 1.0)})
    bottom = span_max * (1.5 + 0.32 * max(1, len(markers) - 1))
    ax.set_aspect("equal")
    ax.set_xlim(-0.02 * length, 1.02 * length)
    ax.set_ylim(-bottom, span_max * 1.25)
    ax.set_xlabel("distance from the nose tip [m]")
    ax.set_yticks([])
    ax.grid(False)
    for side in ("left", "right", "top"):
        ax.spines[side].set_visible(False)
    return fig


def fin_panels_projected(outline_x, outline_y, count: int) -> list[tuple]:
    """Project the panels of a fin set onto the side-view plane.

    Panel k sits at roll angle 2 pi k / count from the upward vertical; its
    outline's distance from the axis is scaled by the cosine of that angle.
    """
    panels = []
    for k in range(count):
        c = math.cos(2 * math.pi * k / count)
        if abs(c) < 0.05:
            continue  # edge-on: a line along the axis, hidden by the body
        panels.append((np.asarray(outline_x), np.asarray(outline_y) * c, abs(abs(c) - 1) < 1e-9))
    return panels


@in_report_style
def time_histories(time, series, burn_time: float | None = None, limits=None,
                   marks=()) -> Figure:
    """Stacked plots sharing a time axis.

    ``series`` is a list of (label with unit, values); ``limits`` maps a series'
    index to the (label, y) requirement limits drawn on it. ``burn_time`` draws a
    "burnout" line; ``marks``, a list of (label, time), draws several event lines
    instead (the staging events of a multi-stage flight), labelled in the top plot.
    """
    fig = _figure(1.55 * len(series) + 0.4)
    axes = fig.subplots(len(series), 1, sharex=True)
    axes = np.atleast_1d(axes)
    marks = list(marks) or ([("burnout", burn_time)] if burn_time is not None else [])
    for k, (ax, (label, values)) in enumerate(zip(axes, series)):
        ax.plot(*_thin(time, values), color=BODY_COLOUR)
        ax.set_ylabel(label)
        for _name, t in marks:
            ax.axvline(t, color="0.4", lw=0.8, ls="--")
        if limits and limits.get(k):
            _limit_lines(ax, limits[k])
            ax.legend(fontsize=6.3, loc="best")
    for j, (name, t) in enumerate(sorted(marks, key=lambda m: m[1])):
        # one row per event, so close events' labels do not overprint
        axes[0].annotate(name, (t, 1.0), xycoords=("data", "axes fraction"),
                         xytext=(3, -10 - 9 * j), textcoords="offset points", fontsize=7.5,
                         color="0.3")
    axes[-1].set_xlabel("time from ignition [s]")
    return fig


@in_report_style
def thrust_curve(time, thrust, average_thrust: float, label: str) -> Figure:
    """Thrust against time with the average thrust over the burn."""
    fig = _figure(2.4)
    ax = fig.add_subplot()
    ax.plot(time, thrust, color=BODY_COLOUR, label=label)
    ax.fill_between(time, 0, thrust, color=BODY_COLOUR, alpha=0.15, lw=0)
    ax.axhline(average_thrust, color="#b5523b", lw=1.0, ls="--",
               label=f"average {average_thrust:.4g} N")
    ax.set_xlabel("time from ignition [s]")
    ax.set_ylabel("thrust [N]")
    # headroom above the curve for the legend (a flat thrust would run under it)
    ax.set_ylim(0.0, 1.3 * max(float(np.max(thrust)), average_thrust))
    # a little room left of ignition, so that an ignition spike does not hide in the axis
    ax.set_xlim(left=-0.02 * float(np.max(time)))
    ax.legend(loc="upper right", fontsize=7.5, ncol=2)
    return fig


@in_report_style
def atmosphere_profile(altitude_km, temperature, pressure, density, speed_of_sound) -> Figure:
    """Temperature, speed of sound, pressure and density against altitude."""
    fig = _figure(2.7)
    axes = fig.subplots(1, 3, sharey=True)
    axes[0].plot(temperature, altitude_km, color=BODY_COLOUR)
    axes[0].set_xlabel("temperature [K]")
    axes[0].set_ylabel("geometric altitude [km]")
    axes[1].plot(speed_of_sound, altitude_km, color=BODY_COLOUR)
    axes[1].set_xlabel("speed of sound [m/s]")
    axes[2].semilogx(pressure, altitude_km, color=BODY_COLOUR, label="pressure [Pa]")
    axes[2].semilogx(density, altitude_km, color="#b5523b", label="density [kg/m³]")
    log_axis(axes[2].xaxis)
    axes[2].set_xlabel("pressure, density")
    axes[2].legend(fontsize=7, loc="lower left")  # low and thin: no curve there
    return fig


PALETTE = ("#2f5d7c", "#b5523b", "#5a8f4e", "#8a6bb0", "#c49a2c", "#3f9fa8", "#7a7a7a",
           "#a14d7f")


@in_report_style
def side_by_side(x, panels, xlabel: str, height: float = 3.4) -> Figure:
    """One row of line plots sharing an x quantity.

    ``panels`` is a list of (ylabel, curves, hlines) with curves a list of
    (label, y) and hlines a list of (label, value) drawn as dashed lines.
    """
    fig = _figure(height)
    # room between the panels beyond their measured decorations: the PDF sets the SVG's text
    # with its own font metrics, and a y label could touch the panel on its left
    fig.get_layout_engine().set(wspace=0.1)
    axes = np.atleast_1d(fig.subplots(1, len(panels)))
    for ax, (ylabel, curves, hlines) in zip(axes, panels):
        for k, (label, y) in enumerate(curves):
            ax.plot(x, y, color=PALETTE[k % len(PALETTE)], label=label,
                    lw=1.8 if label.startswith("total") else 1.2)
        for k, (label, value) in enumerate(hlines or ()):
            ax.axhline(value, color="0.35", lw=0.8, ls=("--", ":", "-.")[k % 3], label=label)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        entries = len(curves) + len(hlines or ())
        if entries > 3:  # many curves: the legend goes under the plot, not over the data
            longest = max(len(label) for label, _ in list(curves) + list(hlines or ()))
            # two columns of long labels run past a half-width panel (and the page)
            ncol = 2 if longest * len(panels) <= 48 else 1
            ax.legend(fontsize=6.3, loc="upper center", bbox_to_anchor=(0.5, -0.22),
                      ncol=ncol, frameon=False)
        elif entries > 1:
            ax.legend(fontsize=6.5, loc="best")
    return fig


@in_report_style
def stacked_components(x, components, xlabel: str, ylabel: str, overlays=(),
                       height: float = 3.4) -> Figure:
    """Components stacked as filled bands, with optional overlay lines.

    ``components`` is a list of (label, y >= 0); ``overlays`` a list of
    (label, x, y) drawn as lines over the stack (e.g. a fitted law).
    """
    fig = _figure(height)
    ax = fig.subplots()
    labels = [label for label, _ in components]
    values = np.vstack([np.asarray(y, dtype=float) for _, y in components]) if components \
        else np.zeros((0, len(x)))
    if len(values):
        ax.stackplot(x, values, labels=labels,
                     colors=[PALETTE[k % len(PALETTE)] for k in range(len(labels))], alpha=0.75)
    for k, (label, ox, oy) in enumerate(overlays):
        ax.plot(ox, oy, color="black", lw=1.2, ls=("-", "--", ":")[k % 3], label=label)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    # under the plot: inside, it hides the stack's highest part (the transonic peak)
    ax.legend(fontsize=6.3, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=3,
              frameon=False)
    return fig


#: Marker shapes of the points of :func:`xy_lines`, each point its own up to ten.
POINT_MARKERS = ("o", "s", "^", "D", "v", "<", ">", "p", "h", "X")


@in_report_style
def xy_lines(panels, height: float = 3.4, *, log: bool = False, limits=(),
             x_marks=()) -> Figure:
    """A row of line plots, each with its own x: ``panels`` is a list of
    (xlabel, ylabel, curves, points) with curves a list of (label, x, y) and
    points a list of (label, x, y) drawn as markers (events). ``log``: both
    axes logarithmic (a Bode magnitude plot).  ``limits``: (label, y) drawn as
    grey horizontal lines in every panel (requirement limits); ``x_marks``: per
    panel, a list of (label, x) drawn as grey vertical lines."""
    fig = _figure(height)
    axes = np.atleast_1d(fig.subplots(1, len(panels)))
    for j, (ax, (xlabel, ylabel, curves, points)) in enumerate(zip(axes, panels)):
        _limit_lines(ax, limits)
        for label, x in (x_marks[j] if j < len(x_marks) else ()):
            ax.axvline(x, color="0.45", lw=0.8, ls=(0, (1, 2)), label=label)
        if log:
            ax.set_xscale("log")
            ax.set_yscale("log")
            log_axis(ax.xaxis)
            log_axis(ax.yaxis)
        for k, (label, x, y) in enumerate(curves):
            ax.plot(*_thin(x, y), color=PALETTE[k % len(PALETTE)], label=label, lw=1.3)
        for k, (label, x, y) in enumerate(points or ()):
            if label == "this vehicle":  # the one point a reader looks for: filled, larger
                ax.plot([x], [y], marker="*", ms=11, ls="none", color="black", label=label,
                        zorder=6)
                continue
            # black outline, white fill: not to be read as one of the curves' colours
            ax.plot([x], [y], marker=POINT_MARKERS[k % len(POINT_MARKERS)], ms=5, ls="none",
                    color="black", mfc="white", mew=1.2, label=label, zorder=5)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        if len(ax.get_legend_handles_labels()[1]) > 1:
            ax.legend(fontsize=6.3, loc="best")
    return fig


def _limit_lines(ax, limits) -> None:
    """Grey horizontal lines at the requirement limits, (label, y), labelled in the legend."""
    for k, (label, y) in enumerate(limits):
        ax.axhline(y, color="0.45", lw=0.9, ls=("--", "-.")[k % 2], label=label)


@in_report_style
def pole_map(real, imag, time, title: str = "", height: float = 3.6) -> Figure:
    """Short-period poles over the flight, coloured by time (a root-locus style map).

    Both poles of each sample are drawn (imag and -imag); the colour bar is time [s].
    """
    fig = _figure(height)
    ax = fig.subplots()
    real = np.asarray(real, dtype=float)
    imag = np.asarray(imag, dtype=float)
    time = np.asarray(time, dtype=float)
    ok = np.isfinite(real) & np.isfinite(imag)
    real, imag, time = (v[ok] for v in (real, imag, time))
    _t, real, imag, time = _thin(time, real, imag, time, n=150)
    ok = np.ones(real.shape, dtype=bool)
    sc = ax.scatter(np.r_[real[ok], real[ok]], np.r_[imag[ok], -imag[ok]],
                    c=np.r_[time[ok], time[ok]], s=6, cmap="viridis")
    ax.axvline(0.0, color="0.3", lw=0.8)
    ax.set_xlabel("real part [1/s]")
    ax.set_ylabel("imaginary part [rad/s]")
    if title:
        ax.set_title(title)
    fig.colorbar(sc, ax=ax, label="time from ignition [s]")
    return fig
