"""The PDF as a reader gets it: every page renders (pdftoppm), and its text (pdftotext)
holds the key values of summary.json as the report prints them, and the page numbers.

Poppler's tools are installed by .ci/run (poppler-utils); without them the tests skip on
a developer's machine and fail in CI (``CI`` set to true).
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest
from PIL import Image
from pypdf import PdfReader

import aerorep
from aerorep.build import build_report
from aerorep.report.context_types import fmt

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = sorted((ROOT / "vehicles").glob("*.yaml"))
NAMES = [p.stem for p in EXAMPLES]


def poppler(tool: str) -> str:
    path = shutil.which(tool)
    if path is None:
        reason = f"{tool} (Debian: apt-get install poppler-utils) is not installed"
        if os.environ.get("CI", "").strip().lower() in {"1", "true", "yes"}:
            pytest.fail(f"{reason}; CI is set, so this fails instead of skipping", pytrace=False)
        pytest.skip(reason)
    return path


@pytest.fixture(autouse=True)
def _poppler_tools():
    """Before any build: skip (or fail in CI) when poppler's tools are missing."""
    poppler("pdftotext")
    poppler("pdftoppm")


def build_as_the_cli_does(vehicle_file: Path, out: Path, *, pdf: bool) -> Path:
    """``aerorep build FILE -o OUT [--no-pdf] -q``, in this process: whatever kind of file
    (one vehicle, stages, ...) the command takes, it is built the way a user builds it."""
    from aerorep.cli import main

    stderr = io.StringIO()
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(stderr):
        code = main(["build", str(vehicle_file), "-o", str(out), "-q"]
                    + ([] if pdf else ["--no-pdf"]))
    assert code == 0, f"aerorep build {vehicle_file.name} exited {code}: {stderr.getvalue()}"
    return out


class Reports:
    """Report folders built on first use and kept: one broken vehicle fails only its tests."""

    def __init__(self, base: Path):
        self.base, self.done = base, {}

    def __getitem__(self, name: str) -> Path:
        if name not in self.done:
            try:
                self.done[name] = build_as_the_cli_does(ROOT / "vehicles" / f"{name}.yaml",
                                                        self.base / name, pdf=True)
            except Exception as exc:  # kept, so that the vehicle's other tests fail at once
                self.done[name] = exc
        if isinstance(self.done[name], Exception):
            raise self.done[name]
        return self.done[name]


@pytest.fixture(scope="module")
def pdf_reports(tmp_path_factory) -> Reports:
    """Each example's report folder with its PDF, built once for this module."""
    return Reports(tmp_path_factory.mktemp("pdf-reports"))


def pdf_pages_text(pdf: Path) -> list[str]:
    """pdftotext's text, one string per page (it ends each page with a form feed)."""
    done = subprocess.run([poppler("pdftotext"), "-enc", "UTF-8", str(pdf), "-"],
                          check=True, capture_output=True)
    pages = done.stdout.decode("utf-8").split("\f")
    if pages and not pages[-1].strip():
        pages.pop()
    return pages


def squeeze(text: str) -> str:
    """Runs of white space as one space: pdftotext breaks lines where the layout does."""
    return re.sub(r"\s+", " ", text).strip()


def shown(value: float, digits: tuple[int, ...] = (4,)) -> set[str]:
    """The ways the report may print ``value``: aerorep's ``fmt`` with these digits, with a
    hyphen-minus or a typographic minus."""
    out = set()
    for d in digits:
        text = fmt(value, d)
        out |= {text, text.replace("-", "−")}
    return out


def printed(text: str, numbers: set[str]) -> bool:
    """Whether one of ``numbers`` stands in ``text`` as a whole number (not inside another)."""
    return any(re.search(rf"(?<![\d.]){re.escape(n)}(?![\d]|\.\d)", text) for n in numbers)


@pytest.mark.parametrize("name", NAMES)
def test_every_pdf_page_renders(pdf_reports, name, tmp_path):
    pdf = pdf_reports[name] / "report.pdf"
    count = len(PdfReader(pdf).pages)
    assert count >= 5
    subprocess.run([poppler("pdftoppm"), "-r", "40", "-png", str(pdf), str(tmp_path / "page")],
                   check=True, capture_output=True)
    pages = sorted(tmp_path.glob("page-*.png"))
    assert len(pages) == count
    for page in pages:
        assert page.stat().st_size > 500, f"{page.name} is empty"
        with Image.open(page) as image:
            image.verify()
        with Image.open(page) as image:
            width, height = image.size
            assert 0.6 < width / height < 0.8, f"{page.name}: {width}x{height} is not A4 upright"
            # not blank: some ink on the page (the running header alone is grey small print)
            inked = sum(image.convert("L").point(lambda v: 255 if v < 235 else 0).histogram()[255:])
            assert inked > 50, f"{page.name} is blank ({inked} inked pixels)"


@pytest.mark.parametrize("name", NAMES)
def test_pdf_text_holds_the_summary(pdf_reports, name):
    folder = pdf_reports[name]
    summary = json.loads((folder / "summary.json").read_text())
    pages = pdf_pages_text(folder / "report.pdf")
    text = squeeze("\n".join(pages))
    assert summary["vehicle"] in text
    if summary.get("revision"):
        assert re.search(rf"Revision {re.escape(summary['revision'])}\b", text)
    # the hash may be broken over lines (it wraps anywhere)
    assert summary["input_sha256"] in re.sub(r"\s+", "", text)
    # 4 significant figures, as the report's fmt() prints them (key figures, tables)
    for key in ("liftoff_mass_kg", "burnout_mass_kg", "total_impulse_n_s", "length_m",
                "cg_liftoff_m"):
        assert printed(text, shown(summary[key])), f"{key} = {summary[key]} not in the PDF"
    # the static margin: 3 significant figures in the key figures, 4 in the tables
    for when, value in summary["static_margin_at_design_mach_cal"].items():
        assert printed(text, shown(value, (3, 4))), (
            f"static margin at {when} = {value} not in the PDF")
    # the requirements table's values, whole (a narrow column once broke 0.04724 in two)
    for key, check in summary["requirements"].items():
        if check["value"] is not None:
            scale = 1e-3 if key.startswith("max_") else 1.0  # pressures printed in kPa
            assert printed(text, shown(check["value"] * scale)), (
                f"requirement {key} = {check['value']} not in the PDF")


@pytest.mark.parametrize("name", NAMES)
def test_every_pdf_page_is_numbered(pdf_reports, name):
    pages = pdf_pages_text(pdf_reports[name] / "report.pdf")
    total = len(pages)
    assert total == len(PdfReader(pdf_reports[name] / "report.pdf").pages)
    for number, page in enumerate(pages, start=1):
        assert f"page {number} of {total}" in squeeze(page), f"page {number} has no page number"


# --- user text with markup is printed as text --------------------------------------------------

EVIL_NAME = """Evil <script>alert(1)</script> <b>bold-name</b> & "double" 'single' rocket"""
EVIL_DESCRIPTION = ("""Tom & Jerry's "rocket" <b>bold-description</b> <img src=x onerror=alert(2)>"""
                    """ <script>alert("d")</script> </p><p>end""")
EVIL_REVISION = """A&B "2" <i>x</i>"""


def test_markup_in_the_name_is_printed_as_text(tmp_path):
    lines = (ROOT / "vehicles" / "model_rocket.yaml").read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("name:"))
    end = next(i for i, line in enumerate(lines) if line.startswith("body:"))
    head = [f"name: {json.dumps(EVIL_NAME)}", f"description: {json.dumps(EVIL_DESCRIPTION)}",
            f"revision: {json.dumps(EVIL_REVISION)}"]
    path = tmp_path / "evil.yaml"
    path.write_text("\n".join(lines[:start] + head + lines[end:]) + "\n")
    folder = build_report(aerorep.load_vehicle(path), tmp_path / "out", pdf=True)
    pages = [re.sub(r"\s+", "", page) for page in pdf_pages_text(folder / "report.pdf")]
    # compared without white space: the lines may break anywhere, even inside "</b>"
    text = "".join(pages)
    for value in (EVIL_NAME, EVIL_DESCRIPTION, EVIL_REVISION):
        assert re.sub(r"\s+", "", value) in text, f"{value!r} is not printed as it was written"
    # the running header (from the title) carries it too, on the pages after the first
    assert all(re.sub(r"\s+", "", EVIL_NAME) in page for page in pages[1:])
