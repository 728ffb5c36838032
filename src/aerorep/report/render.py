"""Lay a :class:`~aerorep.report.context.ReportContext` out as HTML (jinja2).

The HTML is self-contained: the stylesheet is inlined and the figures are
inline SVG, so the one file can be mailed, archived or opened on a phone. The
PDF is made from the same HTML (:mod:`aerorep.report.pdf`) with the print rules
(page numbers, running header) of the same stylesheet.
"""

from __future__ import annotations

import itertools
from functools import lru_cache

import jinja2

from aerorep.report import templates_dir
from aerorep.report.context import ReportContext
from aerorep.report.context_types import FigureData, Row, Table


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
    env.globals["column_widths"] = column_widths
    return env


def render_html(context: ReportContext, *, for_print: bool = False) -> str:
    """The report as one self-contained HTML document; ``for_print``: the one WeasyPrint
    makes the PDF of, whose tables have their column widths set (:func:`column_widths`)."""
    env = _environment()
    css = (templates_dir() / "report.css").read_text(encoding="utf-8")
    return env.get_template("report.html.j2").render(ctx=context, css=css, for_print=for_print)


#: Characters of table text across the PDF's text width (178 mm at 8.2 pt), and each
#: cell's padding in characters.
_PRINT_LINE_CHARACTERS = 112
_CELL_PADDING_CHARACTERS = 2


#: Words longer than this may break inside a PDF table cell when a table's longest words
#: do not fit side by side [characters].
_LONG_WORD_CHARACTERS = 14


def column_widths(rows) -> list[float]:
    """Column widths [% of the table] for the PDF's fixed table layout, from the text of
    ``rows`` (the header among them), as CSS's automatic layout would share them out: each
    column at least its longest word, the rest of the line in proportion to how much more
    its longest cell needs. WeasyPrint's automatic layout measures every cell twice, which
    took a quarter of the report's layout time; a fixed layout with these widths lays out
    alike. ``rows`` may be :class:`Row` (label, value, unit, note)."""
    cells = [(row.label, row.value, row.unit, row.note) if isinstance(row, Row) else row
             for row in rows]
    columns = list(itertools.zip_longest(*[[str(cell) for cell in row] for row in cells],
                                         fillvalue=""))
    if not columns:
        return []
    least = [max((len(word) for text in column for word in text.split()), default=1)
             for column in columns]
    most = [max(n, min(80, max(len(text) for text in column)))
            for n, column in zip(least, columns, strict=True)]
    line = max(_PRINT_LINE_CHARACTERS - _CELL_PADDING_CHARACTERS * len(columns), len(columns))
    if sum(least) > line:
        # the longest words do not fit side by side: let the long names (identifiers) break,
        # so that the short words of the other columns ("known gap") stay whole
        least = [min(n, _LONG_WORD_CHARACTERS) for n in least]
    if sum(most) <= line:
        widths = [float(m) for m in most]
    elif sum(least) >= line:
        widths = [float(m) for m in least]
    else:
        spare = [m - n for m, n in zip(most, least, strict=True)]
        share = (line - sum(least)) / max(sum(spare), 1)
        widths = [n + share * s for n, s in zip(least, spare, strict=True)]
    widths = [max(w, 1.0) + _CELL_PADDING_CHARACTERS for w in widths]
    total = sum(widths)
    return [round(100.0 * w / total, 2) for w in widths]
