"""Lay a :class:`~aerorep.report.context.ReportContext` out as HTML (jinja2) and PDF (WeasyPrint).

The HTML is self-contained: the stylesheet is inlined and the figures are
inline SVG, so the one file can be mailed, archived or opened on a phone. The
PDF is rendered from the same HTML with print rules (page numbers, running
header) from the same stylesheet.
"""

from __future__ import annotations

import base64
import logging
import re
from functools import lru_cache
from pathlib import Path

import jinja2

from aerorep.errors import AerorepError
from aerorep.report.context import ReportContext
from aerorep.report.context_types import FigureData, Row, Table


def templates_dir() -> Path:
    """Where the templates are: inside the installed package, or the repository's ``templates/``."""
    here = Path(__file__).resolve().parent.parent
    for candidate in (here / "templates", here.parent.parent / "templates"):
        if (candidate / "report.html.j2").is_file():
            return candidate
    raise AerorepError("the report templates are missing from this installation "
                       f"(looked in {here / 'templates'} and {here.parent.parent / 'templates'})")


@lru_cache(maxsize=1)
def _environment() -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(templates_dir())),
        autoescape=jinja2.select_autoescape(default=True, default_for_string=True),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )
    env.tests["table"] = lambda item: isinstance(item, Table)
    env.tests["figure"] = lambda item: isinstance(item, FigureData)
    env.tests["row"] = lambda item: isinstance(item, Row)
    return env


def render_html(context: ReportContext) -> str:
    """The report as one self-contained HTML document."""
    env = _environment()
    css = (templates_dir() / "report.css").read_text(encoding="utf-8")
    return env.get_template("report.html.j2").render(ctx=context, css=css)


_INLINE_SVG = re.compile(r"<svg\b.*?</svg>", re.DOTALL)


def _svg_as_image(match: re.Match) -> str:
    data = base64.b64encode(match.group(0).encode("utf-8")).decode("ascii")
    return ('<img alt="" style="width: 100%; height: auto; display: block" '
            f'src="data:image/svg+xml;base64,{data}">')


def pdf_html(html: str) -> str:
    """``html`` with each inline SVG figure as an SVG image: the same vector figure, but
    WeasyPrint then draws it without running the page's CSS cascade over every SVG node,
    which takes it about 40 % less time."""
    return _INLINE_SVG.sub(_svg_as_image, html)


def prepare_pdf() -> None:
    """Import WeasyPrint and let it find its fonts (about 1.5 s, the first time in a
    process): a build does this in a second process while it computes."""
    _weasyprint()(string="<p>aerorep</p>").render()


def _weasyprint():
    try:
        from weasyprint import HTML
    except (ImportError, OSError) as exc:  # OSError: the Pango system library is missing
        raise AerorepError(
            "cannot make the PDF: WeasyPrint could not load "
            f"({exc.__class__.__name__}: {str(exc).splitlines()[0][:200]}). On Debian or Ubuntu "
            "install its system libraries with 'apt-get install libpango-1.0-0 "
            "libpangoft2-1.0-0', or build without the PDF using --no-pdf") from None
    for name in ("weasyprint", "fontTools", "fontTools.subset"):
        logging.getLogger(name).setLevel(logging.ERROR)
    return HTML


def render_pdf(html: str) -> bytes:
    """The report as PDF bytes, rendered by WeasyPrint from ``html`` (:func:`pdf_html`)."""
    HTML = _weasyprint()
    return HTML(string=pdf_html(html), base_url=str(templates_dir())).write_pdf()


def _viewbox_number(x: float) -> str:
    return f"{x:f}".rstrip("0").rstrip(".")  # as matplotlib writes a viewBox


def figure_placeholder(number: int, width_pt: float, height_pt: float) -> str:
    """An empty SVG the size of figure ``number``: :func:`render_pdf_in_two_parts` lays the
    pages out with it while the figure is drawn."""
    return (f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {_viewbox_number(width_pt)} '
            f'{_viewbox_number(height_pt)}" data-aerorep-figure="{int(number)}"></svg>')


_PLACEHOLDER = re.compile(r'<svg xmlns="http://www.w3.org/2000/svg" viewBox="[^"]*" '
                          r'data-aerorep-figure="(\d+)"></svg>')


def render_pdf_in_two_parts(receive) -> bytes:
    """The report as PDF bytes, laid out while its figures are still being drawn.

    ``receive()`` gives first the report's HTML with each figure a
    :func:`figure_placeholder`, then the list of the figures' SVG in placeholder order.
    WeasyPrint lays the pages out from the first (a figure's box depends only on its
    aspect ratio, which its placeholder has); each placeholder's image is then replaced by
    its figure and the pages are drawn. The PDF is, byte for byte, the one
    :func:`render_pdf` makes of the finished HTML (tested), which is what this does
    instead if the images cannot be replaced (WeasyPrint's layout tree is not public API).
    """
    HTML = _weasyprint()
    from weasyprint.text.fonts import FontConfiguration

    fonts = FontConfiguration()
    html = receive()
    document = HTML(string=pdf_html(html), base_url=str(templates_dir())).render(
        font_config=fonts)
    svgs = receive()
    if _put_figures_in(document, svgs, fonts):
        return document.write_pdf()
    return render_pdf(_PLACEHOLDER.sub(lambda m: svgs[int(m.group(1))], html))


def _replaced_boxes(document):
    from weasyprint.formatting_structure.boxes import ReplacedBox

    for page in document.pages:
        for box in page._page_box.descendants():
            if isinstance(box, ReplacedBox):
                yield box


def _placeholder_number(box) -> int | None:
    src = box.element.get("src") if box.element is not None else None
    prefix = "data:image/svg+xml;base64,"
    if not src or not src.startswith(prefix) or len(src) > 1000:
        return None  # not a placeholder (they are short)
    match = _PLACEHOLDER.fullmatch(base64.b64decode(src[len(prefix):]).decode("utf-8"))
    return int(match.group(1)) if match else None


def _put_figures_in(document, svgs: list[str], fonts) -> bool:
    """Replace each placeholder image of the laid-out ``document`` by its figure, read by
    WeasyPrint from a document of the figures alone; False (nothing to rely on) when any
    placeholder is not found or WeasyPrint's internals are not as expected."""
    HTML = _weasyprint()
    try:
        drawn = HTML(string=pdf_html("".join(f"<p>{svg}</p>" for svg in svgs)),
                     base_url=str(templates_dir())).render(font_config=fonts)
        images = [box.replacement for box in _replaced_boxes(drawn)]
        if len(images) != len(svgs):
            return False
        replaced = set()
        for box in _replaced_boxes(document):
            number = _placeholder_number(box)
            if number is not None and number < len(images):
                box.replacement = images[number]
                replaced.add(number)
        return replaced == set(range(len(svgs)))
    except (AttributeError, ImportError, TypeError, ValueError):  # internals changed
        return False
