"""The PDF laid out while its figures are drawn (render_pdf_in_two_parts) is the PDF of the
finished HTML, byte for byte, with the figures in their places."""

from __future__ import annotations

import io
from pathlib import Path

import pytest
from matplotlib.figure import Figure
from pypdf import PdfReader

import aerorep
from aerorep.build import build_report
from aerorep.report import figures, pdf, render

ROOT = Path(__file__).resolve().parents[2]


def _figure(label: str, height: float) -> figures.PendingFigure:
    fig = Figure(figsize=(figures.PAGE_WIDTH_IN, height), layout="constrained")
    ax = fig.add_subplot()
    ax.plot([0, 1, 2], [0, 1, 4])
    ax.set_xlabel(label)
    return figures.PendingFigure(fig)


def _document(parts) -> str:
    body = "".join(f"<p>Paragraph {i}: " + "text " * 200 + f"</p><figure>{part}</figure>"
                   for i, part in enumerate(parts))
    return f"<!DOCTYPE html><html><head><title>t</title></head><body>{body}</body></html>"


@pytest.fixture(scope="module")
def pending():
    return [_figure("first axis label", 3.0), _figure("second axis label", 2.2),
            _figure("third axis label", 4.1)]


def _two_parts(pending):
    layout = _document(pdf.figure_placeholder(k, *p.size_pt) for k, p in enumerate(pending))
    svgs = [figures._svg_text(p.figure) for p in pending]
    parts = iter([layout] + [(k, svgs[k]) for k in (2, 0, 1)])  # in any order
    return pdf.render_pdf_in_two_parts(lambda: next(parts)), _document(svgs)


def test_a_placeholder_has_the_aspect_ratio_of_its_figure(pending):
    for k, p in enumerate(pending):
        svg = figures._svg_text(p.figure)
        box = svg[svg.index('viewBox="') + 9:].split('"')[0]
        assert f'viewBox="{box}"' in pdf.figure_placeholder(k, *p.size_pt)


def test_the_pdf_laid_out_before_its_figures_is_the_pdf_of_the_finished_html(pending,
                                                                            monkeypatch):
    replaced = []
    put = pdf._wait_for_figures_in
    monkeypatch.setattr(pdf, "_wait_for_figures_in", lambda *a: replaced.append(put(*a)) or
                        replaced[-1])
    made, finished = _two_parts(pending)
    assert replaced == [True]  # the figures went into the laid-out pages
    assert made == pdf.render_pdf(finished)
    text = "\n".join(page.extract_text() for page in PdfReader(io.BytesIO(made)).pages)
    for label in ("first axis label", "second axis label", "third axis label"):
        assert label in text


def test_when_the_figures_cannot_be_put_in_the_pages_the_finished_html_is_rendered(
        pending, monkeypatch):
    monkeypatch.setattr(pdf, "_wait_for_figures_in", lambda *a: False)
    made, finished = _two_parts(pending)
    assert made == pdf.render_pdf(finished)


def test_a_figure_not_of_its_placeholders_size_gives_the_pdf_of_the_finished_html(pending):
    layout = _document(pdf.figure_placeholder(k, *p.size_pt) for k, p in enumerate(pending))
    svgs = [figures._svg_text(p.figure) for p in pending]
    # as with a user's savefig.bbox: tight: the drawn figure is not the size laid out for it
    svgs[1] = svgs[1].replace('viewBox="0 0 482.4 158.4"', 'viewBox="0 0 490.8 150.2"', 1)
    assert 'viewBox="0 0 490.8 150.2"' in svgs[1]
    parts = iter([layout] + list(enumerate(svgs)))
    made = pdf.render_pdf_in_two_parts(lambda: next(parts))
    assert made == pdf.render_pdf(_document(svgs))


def test_a_report_build_puts_every_figure_in_the_laid_out_pages(tmp_path, monkeypatch):
    replaced = []
    put = pdf._wait_for_figures_in
    monkeypatch.setattr(pdf, "_wait_for_figures_in", lambda *a: replaced.append(put(*a)) or
                        replaced[-1])
    vehicle = aerorep.load_vehicle(ROOT / "vehicles" / "model_rocket.yaml")
    folder = build_report(vehicle, tmp_path / "out", jobs=1)
    assert replaced == [True]
    text = "\n".join(page.extract_text() for page in PdfReader(folder / "report.pdf").pages)
    assert "time from ignition [s]" in text  # an axis label, drawn in the PDF


def test_print_column_widths_share_the_line_as_automatic_layout_would():
    from aerorep.report.context_types import Row

    header = ("component", "method", "M 0.3")
    short = render.column_widths([header, ("body", "flat plate", "0.249")])
    assert abs(sum(short) - 100.0) < 0.05
    # it all fits on a line: each column in proportion to its longest cell (and padding)
    assert short[1] > short[0] > short[2]
    long_text = "flat plate (14.2-13)/(14.2-14) mixed at Re_tr (Prandtl), Van Driest II " * 3
    wide = render.column_widths([header, ("haack nose wave drag", long_text, "0.0453")])
    assert abs(sum(wide) - 100.0) < 0.05
    # too long for a line: the long column takes the spare room, the others keep their words
    chars = [w / 100.0 * render._PRINT_LINE_CHARACTERS for w in wide]
    assert chars[0] >= len("component") and chars[2] >= len("0.0453")
    assert wide[1] > 60
    ragged = render.column_widths([header, ("body", "flat plate")])  # a short row
    assert len(ragged) == 3
    word = "x" * 120  # a word longer than the longest cell allowed for
    assert render.column_widths([("a", word), ("b", "c")])[1] > 90
    rows = render.column_widths([Row("Apogee", "80277", "m above the site", "max Mach 4.65")])
    assert len(rows) == 4 and abs(sum(rows) - 100.0) < 0.05
    assert render.column_widths([]) == []


def test_only_the_pdf_html_has_the_fixed_table_layout(tmp_path):
    from aerorep import parallel
    from aerorep.report.context import build_context
    from aerorep.results import compute_results

    vehicle = aerorep.load_vehicle(ROOT / "vehicles" / "model_rocket.yaml")
    with parallel.lanes(1):
        context = build_context(compute_results(vehicle, fly=False))
    screen = render.render_html(context)
    printed = render.render_html(context, for_print=True)
    assert "<colgroup>" not in screen and 'class="print-layout"' not in screen
    assert printed.count("<colgroup>") == printed.count("<table") - 1  # all but the title block
    assert ".print-layout table { table-layout: fixed; }" in printed
