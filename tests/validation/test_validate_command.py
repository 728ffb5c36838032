"""``aerorep validate`` (aerorep.validation.report): the validation suite as a product.

It runs the same load_cases/run_case as test_validation.py and judges each
comparison as those tests do, so on the real cases it must exit 0 exactly when
that suite has no failure: every miss is a recorded known gap (strict xfail),
and none of them passes. A tmp copy of a case with a deliberately broken
tolerance must exit 1, as must a recorded gap that now passes.

The sub-command is driven through its own parser (add_validate_parser), as
cli.py does once it registers it.
"""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

import pytest
import yaml

from aerorep.errors import AerorepError, InputError
from aerorep.validation import load_cases
from aerorep.validation.report import add_validate_parser, run_validation

HERE = Path(__file__).parent
CASES = HERE / "cases"
KNOWN_GAPS = yaml.safe_load((HERE / "known_gaps.yaml").read_text()) or {}
SMALL_CASE = "alpha-iii-3fins"  # six single-value comparisons, all passing: quick


def validate(*argv: str) -> int:
    parser = argparse.ArgumentParser(prog="aerorep")
    sub = parser.add_subparsers(dest="command", required=True)
    common = argparse.ArgumentParser(add_help=False)
    add_validate_parser(sub, common)
    args = parser.parse_args(["validate", *argv])
    return args.func(args)


@pytest.fixture(scope="module")
def real(tmp_path_factory):
    out = tmp_path_factory.mktemp("validate") / "report"
    code = validate("-o", str(out), "--no-pdf", "-q")
    return code, out, json.loads((out / "validation.json").read_text())


def _small_root(tmp_path: Path, tolerance_text: str | None = None) -> Path:
    root = tmp_path / "cases"
    shutil.copytree(CASES / SMALL_CASE, root / SMALL_CASE)
    if tolerance_text is not None:
        path = root / SMALL_CASE / "case.yaml"
        text = path.read_text()
        assert "relative: 0.01\n" in text
        path.write_text(text.replace("relative: 0.01\n", tolerance_text, 1))
    return root


def test_real_cases_pass_with_their_known_gaps(real):
    code, out, data = real
    assert code == 0, data["problems"]
    assert sorted(p.name for p in out.iterdir()) == ["index.html", "validation.json"]
    assert data["exit_code"] == 0
    assert data["counts"]["fail"] == 0 and data["counts"]["known gap fixed"] == 0
    assert data["counts"]["pass"] > 0 and data["counts"]["known gap"] > 0


def test_json_lists_every_case_and_comparison(real):
    _, _, data = real
    cases = load_cases(CASES)
    listed = {c["name"]: {k["name"] for k in c["comparisons"]} for c in data["cases"]}
    assert set(listed) == {c.name for c in cases}
    for case in cases:
        assert {k.name for k in case.comparisons} <= listed[case.name]
    for case in data["cases"]:
        for comp in case["comparisons"]:
            assert comp["points"], (case["name"], comp["name"])
            assert comp["tolerance"]["reason"]
            assert comp["status"] in ("pass", "known gap")
    # the drag validation: one comparison per Arcas Robin configuration, 44 readings in all
    drag = [k for c in data["cases"] for k in c["comparisons"] if k["name"] == "forebody_drag"]
    assert len(drag) == 4 and sum(len(k["points"]) for k in drag) == 44
    assert [t["status"] for t in data["targets"]] == ["known gap", "known gap"]


def test_known_gaps_are_shown_as_gaps_with_their_reasons(real):
    _, _, data = real
    checks = {}
    for case in data["cases"]:
        for comp in case["comparisons"]:
            key = f"{case['name']}/{comp['name']}"
            checks[key] = comp["tolerance"]
            if comp["peers"] is not None:
                checks[key + " peers"] = comp["peers"]
    for key, reason in KNOWN_GAPS.items():
        assert checks[key]["status"] == "known gap", key
        assert checks[key]["note"] == reason
    passed = [k for k, c in checks.items() if c["status"] == "pass"]
    assert not set(passed) & set(KNOWN_GAPS)


def test_html_has_a_section_per_case(real):
    _, out, data = real
    html = (out / "index.html").read_text()
    for case in data["cases"]:
        assert f'<section id="case-{case["name"]}"' in html
        assert case["title"].split(",")[0].replace("&", "&amp;") in html
    plotted = sum(len(k["points"]) > 1 for c in data["cases"] for k in c["comparisons"])
    assert plotted > 20
    assert html.count("<svg") == plotted  # a plot for every comparison of more than one point
    assert "known gap" in html and "DATCOM 97" in html and "OpenRocket 15.03" in html
    assert "<script" not in html.lower()


def test_a_broken_tolerance_exits_1(tmp_path, capsys):
    root = _small_root(tmp_path, "relative: 1.0e-12\n")
    out = tmp_path / "report"
    assert validate("-o", str(out), "--cases", str(root), "--no-pdf", "-q") == 1
    err = capsys.readouterr().err
    assert f"FAIL {SMALL_CASE}/cn_alpha" in err
    data = json.loads((out / "validation.json").read_text())
    comp = data["cases"][0]["comparisons"][0]
    assert comp["name"] == "cn_alpha" and comp["status"] == "fail"
    assert data["exit_code"] == 1


def test_a_passing_copy_exits_0_and_writes_the_pdf(tmp_path):
    root = _small_root(tmp_path)
    out = tmp_path / "report"
    assert validate("-o", str(out), "--cases", str(root), "-q") == 0
    assert (out / "report.pdf").read_bytes()[:5] == b"%PDF-"
    data = json.loads((out / "validation.json").read_text())
    assert [c["name"] for c in data["cases"]] == [SMALL_CASE]
    assert data["known_gaps_file"] is None and data["targets"] == []


def test_a_known_gap_that_now_passes_exits_1(tmp_path, capsys):
    root = _small_root(tmp_path)
    gaps = tmp_path / "known_gaps.yaml"
    gaps.write_text(f'{SMALL_CASE}/cn_alpha: "recorded when the slope was 3 % off the value"\n')
    out = tmp_path / "report"
    assert validate("-o", str(out), "--cases", str(root), "--no-pdf", "-q") == 1
    err = capsys.readouterr().err
    assert "known gap fixed, remove it from known_gaps.yaml" in err
    data = json.loads((out / "validation.json").read_text())
    assert data["cases"][0]["comparisons"][0]["status"] == "known gap fixed"


def test_a_gap_naming_no_comparison_exits_1(tmp_path):
    root = _small_root(tmp_path)
    gaps = tmp_path / "elsewhere.yaml"
    gaps.write_text(f'{SMALL_CASE}/no_such_comparison: "a gap of a comparison since renamed"\n')
    outcome = run_validation(tmp_path / "report", pdf=False, cases_root=root, known_gaps=gaps)
    assert outcome.exit_code == 1 and "no_such_comparison" in outcome.problems[0]


def test_a_gap_naming_no_case_exits_1(tmp_path):
    # fuzzing: a gap recorded for a case that is not in the cases folder was ignored
    root = _small_root(tmp_path)
    gaps = tmp_path / "elsewhere.yaml"
    gaps.write_text('no-such-case/cn_alpha: "a gap of a case since removed"\n')
    outcome = run_validation(tmp_path / "report", pdf=False, cases_root=root, known_gaps=gaps)
    assert outcome.exit_code == 1 and "names no case in" in outcome.problems[0]


@pytest.mark.parametrize("content, words", [
    ("a: [1,\n", "is not valid YAML"),
    (None, "is a folder"),
], ids=["broken-yaml", "folder"])
def test_a_bad_known_gaps_file_is_named_with_its_line(tmp_path, content, words):
    from aerorep.validation.report import read_known_gaps

    path = tmp_path / "gaps.yaml"
    if content is None:
        path.mkdir()
    else:
        path.write_text(content)
    with pytest.raises(AerorepError, match=words) as info:
        read_known_gaps(path)
    assert "<unicode string>" not in str(info.value)
    if content is not None:
        assert f"{path}:" in str(info.value)  # with its line


def test_replaces_its_own_report_but_no_other_folder(tmp_path):
    root = _small_root(tmp_path)
    out = tmp_path / "report"
    run_validation(out, pdf=False, cases_root=root)
    (out / "index.html").write_text("old")
    run_validation(out, pdf=False, cases_root=root)  # an earlier validation report: replaced
    assert (out / "index.html").read_text() != "old"
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("keep me")
    with pytest.raises(AerorepError, match="refusing"):
        run_validation(mine, pdf=False, cases_root=root)
    vehicle_report = tmp_path / "vehicle"
    vehicle_report.mkdir()
    (vehicle_report / "summary.json").write_text('{"aerorep_version": "0"}')
    with pytest.raises(AerorepError, match="refusing"):
        run_validation(vehicle_report, pdf=False, cases_root=root)
    assert (mine / "notes.txt").read_text() == "keep me"


def test_without_the_cases_asks_for_them(tmp_path, monkeypatch):
    from aerorep.validation import report

    monkeypatch.setattr(report, "default_root", lambda: tmp_path / "not-installed")
    with pytest.raises(InputError, match="--cases"):
        run_validation(tmp_path / "report", pdf=False)
