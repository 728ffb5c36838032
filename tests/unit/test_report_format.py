"""Number formatting of the report tables."""

from __future__ import annotations

from aerorep.report.context_types import fmt
from aerorep.report.drag_section import _signed


def test_fmt_significant_figures_and_powers_of_ten():
    assert fmt(2417.744, 5) == "2417.7"
    assert fmt(4.89e-6, 3) == "4.89×10⁻⁶"
    assert fmt(2.97e6, 3) == "2.97×10⁶"
    # up to a million: plain digits to the significant figures, not 1.0371×10⁵
    assert fmt(103710.4, 5) == "103710"
    assert fmt(101325.0, 4) == "101300"
    assert fmt(99999.6, 4) == "100000"
    assert fmt(-64000.2, 3) == "-64000"
    assert fmt(None) == "—"
    assert fmt(float("nan")) == "not finite"


def test_fmt_prints_round_off_as_zero_below_the_threshold():
    # the downrange of a vertical flight in still air: integration round-off
    assert fmt(5.511e-17, 4, zero_below=1e-6) == "0"
    assert fmt(-7.3e-9, 4, zero_below=1e-6) == "0"
    assert fmt(2e-6, 4, zero_below=1e-6) == "2×10⁻⁶"
    assert fmt(5.511e-17, 4) == "5.511×10⁻¹⁷"  # no threshold: printed as it is


def test_signed_term():
    assert _signed(0.9327) == "+ 0.9327"
    assert _signed(-0.3125) == "− 0.3125"
