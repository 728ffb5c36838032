"""Report figure helpers."""

import numpy as np

from aerorep.report import figures


def test_log_axis_labels_are_plain_text_powers_of_ten():
    fig = figures._figure(2.0)
    ax = fig.add_subplot()
    ax.loglog(np.geomspace(1e-3, 1e3, 10), np.geomspace(0.5, 4.0, 10))
    figures.log_axis(ax.xaxis)
    figures.log_axis(ax.yaxis)
    major = ax.xaxis.get_major_formatter()
    assert [major(v) for v in (1e-3, 1.0, 1e3, 0.5)] == ["10⁻³", "10⁰", "10³", "0.5"]
    ax.set_xlim(1e-3, 1e3)
    assert ax.xaxis.get_minor_formatter()(2e-3) == ""  # six decades: minor ticks unlabelled
    ax.set_ylim(0.5, 4.0)
    assert ax.yaxis.get_minor_formatter()(2.0) == "2"  # under a decade: labelled, as %g
    svg = figures.to_svg(fig)
    assert "10⁻³" in svg and "$" not in svg  # text, not mathtext
