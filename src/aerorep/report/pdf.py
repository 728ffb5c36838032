"""The report's PDF, made by WeasyPrint from the report's HTML, in a process of its own.

This module imports nothing heavy (WeasyPrint is imported when first needed): ``aerorep
build`` forks the PDF's process (:func:`pdf_renderer`) before it imports the rest of
aerorep, so that WeasyPrint loads while aerorep does. That process lays the pages out
while the figures are still being drawn and draws each page as its figures arrive
(:func:`render_pdf_in_two_parts`).
"""

from __future__ import annotations

import base64
import contextlib
import logging
import re

from aerorep import parallel
from aerorep.errors import AerorepError
from aerorep.report import templates_dir


@contextlib.contextmanager
def pdf_renderer(pdf: bool = True):
    """The PDF renderer of a build (:func:`render_pdf_in_two_parts`), with WeasyPrint's
    import started now: in a second process inside :func:`aerorep.parallel.lanes`
    (:func:`aerorep.parallel.waiting_for_input`), else when the PDF is made. None when
    ``pdf`` is false. ``aerorep build`` starts it before it imports the rest of aerorep and
    hands it to :func:`aerorep.build.build_report` as ``pdf``."""
    if not pdf:
        yield None
        return
    with parallel.waiting_for_input(render_pdf_in_two_parts, prepare=prepare_pdf) as step:
        yield step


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
    """Import WeasyPrint and let it find its fonts (about 0.4 s, the first time in a
    process): a build does this in the PDF's process while aerorep is imported."""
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


_PLACEHOLDER = re.compile(r'<svg xmlns="http://www.w3.org/2000/svg" viewBox="(?P<box>[^"]*)" '
                          r'data-aerorep-figure="(?P<number>\d+)"></svg>')
_VIEWBOX = re.compile(r'<svg\b[^>]*?\bviewBox="([^"]*)"')


class _NotTheSameSize(Exception):
    """A figure arrived with another size than its placeholder's (a user's matplotlib
    settings, say): the pages laid out for it are not right."""


def render_pdf_in_two_parts(receive) -> bytes:
    """The report as PDF bytes, laid out and drawn while its figures are still being drawn.

    ``receive()`` gives first the report's HTML with each figure a
    :func:`figure_placeholder`, then ``(number, svg)`` for each figure, in any order.
    WeasyPrint lays the pages out from the first (a figure's box depends only on its
    aspect ratio, which its placeholder has); it then draws the pages in order, and each
    placeholder, when its turn comes, waits for its figure and draws it. The PDF is, byte
    for byte, the one :func:`render_pdf` makes of the same HTML with the figures in place
    of the placeholders (tested), which is what this does instead if the placeholders
    cannot be found in the laid-out pages (WeasyPrint's layout tree is not public API) or
    a figure does not have its placeholder's size.
    """
    HTML = _weasyprint()
    from weasyprint.text.fonts import FontConfiguration

    fonts = FontConfiguration()
    html = receive()
    sizes = {int(m["number"]): m["box"] for m in _PLACEHOLDER.finditer(html)}
    document = HTML(string=pdf_html(html), base_url=str(templates_dir())).render(
        font_config=fonts)
    arriving = _ArrivingFigures(receive, fonts)
    if _wait_for_figures_in(document, arriving, sizes):
        try:
            return document.write_pdf()
        except _NotTheSameSize:
            pass
    svgs = {number: arriving.svg(number) for number in sizes}
    return render_pdf(_PLACEHOLDER.sub(lambda m: svgs[int(m["number"])], html))


class _ArrivingFigures:
    """The figures as they come from ``receive()``, as WeasyPrint images."""

    def __init__(self, receive, fonts) -> None:
        self._receive, self._fonts = receive, fonts
        self._svgs: dict[int, str] = {}
        self._images: dict[int, object] = {}

    def svg(self, number: int) -> str:
        while number not in self._svgs:
            got, svg = self._receive()
            self._svgs[int(got)] = svg
        return self._svgs[number]

    def image(self, number: int):
        """Figure ``number`` as WeasyPrint reads it in a document of its own; None if it
        cannot (WeasyPrint would draw nothing for it in the whole document either)."""
        if number not in self._images:
            drawn = _weasyprint()(string=pdf_html(f"<p>{self.svg(number)}</p>"),
                                  base_url=str(templates_dir())).render(font_config=self._fonts)
            images = [box.replacement for box in _replaced_boxes(drawn)]
            self._images[number] = images[0] if images else None
        return self._images[number]


class _FigureToCome:
    """In the laid-out pages, in place of a placeholder image: the same size, and drawn as
    figure ``number`` once it has arrived (the two methods WeasyPrint asks of an image
    after layout)."""

    def __init__(self, placeholder, number: int, viewbox: str,
                 arriving: _ArrivingFigures) -> None:
        self._placeholder, self._number, self._arriving = placeholder, number, arriving
        self._viewbox = viewbox

    def get_intrinsic_size(self, image_resolution, font_size):
        return self._placeholder.get_intrinsic_size(image_resolution, font_size)

    def draw(self, stream, concrete_width, concrete_height, style):
        box = _VIEWBOX.search(self._arriving.svg(self._number))
        if box is None or box.group(1) != self._viewbox:
            raise _NotTheSameSize(self._number)
        image = self._arriving.image(self._number)
        if image is not None:
            image.draw(stream, concrete_width, concrete_height, style)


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
    return int(match["number"]) if match else None


def _wait_for_figures_in(document, arriving: _ArrivingFigures, sizes: dict[int, str]) -> bool:
    """Make each placeholder image of the laid-out ``document`` a :class:`_FigureToCome`;
    False (nothing to rely on) when not every placeholder of ``sizes`` (number: viewBox)
    is found or WeasyPrint's internals are not as expected."""
    try:
        found = set()
        for box in _replaced_boxes(document):
            number = _placeholder_number(box)
            if number in sizes:
                box.replacement = _FigureToCome(box.replacement, number, sizes[number],
                                                arriving)
                found.add(number)
        return found == set(sizes)
    except (AttributeError, ImportError, TypeError, ValueError):  # internals changed
        return False
