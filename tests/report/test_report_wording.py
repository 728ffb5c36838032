"""Small helpers behind the report's wording and layout, found by a design review."""

import numpy as np
import pytest

from aerorep.report import render
from aerorep.report.context import atmosphere_top
from aerorep.report.drag_section import full_thrust_restarts
from aerorep.report.flight_section import window_edge_words


def test_an_extreme_at_the_window_end_says_the_flight_goes_further():
    t = np.linspace(0.0, 40.0, 81)
    zeta = 0.06 - 0.001 * t  # falls all flight: the window's lowest is its last sample
    words = window_edge_words(t, zeta, 25.0, 25.0, "min", "ζ")
    assert "falls further after it, to 0.02" in words
    # a minimum inside the window, or a history that turns back up, is the flight's own
    assert window_edge_words(t, zeta, 10.0, 25.0, "min", "ζ") == ""
    bowl = (t - 20.0) ** 2
    assert window_edge_words(t, bowl, 20.0, 25.0, "min", "ζ") == ""
    assert "rises further" in window_edge_words(t, t, 25.0, 25.0, "max", "the margin")


def test_full_thrust_restarts_counts_coasts_inside_the_burn():
    t = np.linspace(0.0, 10.0, 11)
    assert full_thrust_restarts(t, [10, 10, 5, 3, 3, 3, 0, 0, 0, 0, 0], 10.0, 6.0) == 0
    chatter = [10, 10, 0, 10, 0, 0, 10, 3, 0, 0, 0]
    assert full_thrust_restarts(t, chatter, 10.0, 7.0) == 2
    assert full_thrust_restarts(t, chatter, 10.0, 4.0) == 1  # only up to burnout


def test_atmosphere_section_reaches_twice_the_apogee_but_at_least_20_km():
    assert atmosphere_top(300.0, 6800.0) == 20_000.0
    assert atmosphere_top(0.0, 30_000.0) == 60_000.0
    assert atmosphere_top(0.0, 80_000.0) == 100_000.0
    assert atmosphere_top(0.0, None) == 100_000.0


def test_long_names_break_so_short_words_keep_their_column():
    """The validation appendix's longest words (case and comparison names) do not fit side by
    side: they break, and every column of short words keeps its longest word whole ("known
    gap" was printed as "know / n gap")."""
    from aerorep.report import appendix

    table = appendix.validation_status_table()
    rows = [table.header] + list(table.rows)
    widths = render.column_widths(rows)
    assert sum(widths) == pytest.approx(100.0, abs=0.1)
    line = render._PRINT_LINE_CHARACTERS
    for k, width in enumerate(widths):
        longest = max(len(word) for row in rows for word in str(row[k]).split())
        if longest <= render._LONG_WORD_CHARACTERS:
            assert width / 100.0 * line >= longest + render._CELL_PADDING_CHARACTERS, k
