"""Tests of aerorep.aero.roll against strip-theory closed forms derived by hand.

Tolerances: every function here is closed-form arithmetic on the fin geometry,
so closed forms are checked to rel 1e-12 (round-off only). The check of the
trapezoid integral against scipy's quad (default rel. tol. 1.5e-8, on a
polynomial integrand that it integrates exactly up to round-off) uses rel
1e-10.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad

from aerorep.aero.roll import (
    STRIP_SUBSONIC_LIMIT,
    STRIP_SUPERSONIC_LIMIT,
    roll_damping,
    roll_damping_barrowman_strip,
    roll_forcing_cant,
    roll_interference_factor,
    roll_interference_slender_body,
    roll_junction_cone_fraction,
    steady_roll_rate,
)
from aerorep.errors import InputError
from aerorep.vehicle.geometry import FinSet

PI = math.pi
EXACT = 1e-12
D = 0.098
S = PI * D * D / 4


def fins(count=4, root=0.2, tip=0.08, span=0.1, sweep=0.1, radius=0.049, k=1.0, cant=0.0):
    """Default: the fins of vehicles/hpr_k650.yaml."""
    return FinSet(count=count, root_chord=k * root, tip_chord=k * tip, span=k * span,
                  sweep=k * sweep, thickness=k * 0.004, profile="flat",
                  leading_edge=k * 1.78, cant=cant, body_radius=k * radius)


def rectangle(c=0.15, s=0.1, r=0.049, count=4):
    return fins(count=count, root=c, tip=c, span=s, sweep=0.0, radius=r)


def test_rectangular_fin_roll_damping_closed_form():
    # Rectangular panel, chord c, span s, root at r: strip xi in [r, r+s] has incidence
    # -p xi/V and arm xi, so I2 = int c xi^2 dxi = c [(r+s)^3 - r^3]/3 and, with the section
    # slope a0 = CNa_1 S / (c s) of the panel,
    #   C_l_p = -2 N CNa_1 [(r+s)^3 - r^3] / (3 s d^2)   (chord and S cancel).
    c, s, r, n, cna = 0.15, 0.1, 0.049, 4, 5.0
    expected = -2 * n * cna * ((r + s) ** 3 - r**3) / (3 * s * D**2)
    assert roll_damping(rectangle(c, s, r, n), cna, D) == pytest.approx(expected, rel=EXACT)
    # Barrowman's 2-D strips, M = 0: a0 = 2 pi, C_l_p = -2 N (2 pi) c [(r+s)^3 - r^3]/(3 S d^2)
    expected_2d = -4 * PI * n * c * ((r + s) ** 3 - r**3) / (3 * S * D**2)
    assert roll_damping_barrowman_strip(rectangle(c, s, r, n), 0.0, S, D) == pytest.approx(
        expected_2d, rel=EXACT)


def test_trapezoid_strip_integral_matches_quadrature_and_ignores_sweep():
    # I2 = int_0^s c(y) (r + y)^2 dy with c(y) = c_r + (c_t - c_r) y/s, integrated here by quad
    cr, ct, s, r, cna = 0.2, 0.08, 0.1, 0.049, 5.0
    i2 = quad(lambda y: (cr + (ct - cr) * y / s) * (r + y) ** 2, 0.0, s)[0]
    area = 0.5 * (cr + ct) * s
    for sweep in (-0.05, 0.0, 0.1, 0.3):
        got = roll_damping(fins(root=cr, tip=ct, span=s, sweep=sweep, radius=r), cna, D)
        assert got == pytest.approx(-2 * 4 * cna * i2 / (area * D**2), rel=1e-10)


def test_roll_forcing_closed_form_and_sign():
    # rectangle: y_mac = s/2, so C_l_delta = N (r + s/2) CNa_1 / d
    c, s, r, n, cna = 0.15, 0.1, 0.049, 4, 5.0
    got = roll_forcing_cant(rectangle(c, s, r, n), cna, D)
    assert got == pytest.approx(n * (r + s / 2) * cna / D, rel=EXACT)
    assert got > 0   # positive cant, positive rolling moment
    # trapezoid: y_mac = (s/3)(c_r + 2 c_t)/(c_r + c_t)
    y_mac = 0.1 / 3 * (0.2 + 0.16) / 0.28
    assert roll_forcing_cant(fins(), cna, D) == pytest.approx(4 * (0.049 + y_mac) * cna / D,
                                                             rel=EXACT)


def test_vectorised_over_mach():
    cna = np.array([4.9, 5.2, 6.0, 3.1])
    f = fins()
    assert roll_forcing_cant(f, cna, D).shape == (4,)
    clp = roll_damping(f, cna, D)
    assert clp.shape == (4,) and np.all(clp < 0)
    np.testing.assert_allclose(clp / cna, clp[0] / cna[0], rtol=EXACT)


def test_steady_roll_rate_linear_in_cant_and_speed_zero_at_zero_cant():
    f, cna = fins(), 5.0
    cld, clp = roll_forcing_cant(f, cna, D), roll_damping(f, cna, D)
    p1 = steady_roll_rate(cld, math.radians(1.0), clp, 100.0, D)
    assert steady_roll_rate(cld, 0.0, clp, 100.0, D) == 0.0
    assert steady_roll_rate(cld, math.radians(2.0), clp, 100.0, D) == pytest.approx(2 * p1,
                                                                                    rel=EXACT)
    assert steady_roll_rate(cld, math.radians(1.0), clp, 250.0, D) == pytest.approx(2.5 * p1,
                                                                                    rel=EXACT)
    assert steady_roll_rate(cld, -math.radians(1.0), clp, 100.0, D) == pytest.approx(-p1,
                                                                                     rel=EXACT)
    assert p1 > 0
    speeds = np.array([50.0, 100.0, 200.0])
    np.testing.assert_allclose(steady_roll_rate(cld, 0.01, clp, speeds, D) / speeds,
                               steady_roll_rate(cld, 0.01, clp, 1.0, D), rtol=EXACT)


def test_steady_roll_rate_is_the_strip_equilibrium():
    # With forcing and damping from the same panel slope the rate is where the strip-weighted
    # incidence delta - p xi/V has zero moment: p = delta V int c xi / int c xi^2.
    # Rectangle: int c xi = c s (r + s/2), int c xi^2 = c [(r+s)^3 - r^3]/3, so
    #   p = 3 delta V s (r + s/2) / [(r+s)^3 - r^3], whatever CNa_1 (and hence Mach) is.
    c, s, r = 0.15, 0.1, 0.049
    f = rectangle(c, s, r)
    delta, speed = math.radians(1.5), 180.0
    expected = 3 * delta * speed * s * (r + s / 2) / ((r + s) ** 3 - r**3)
    for cna in (2.0, 5.0, 9.0):
        p = steady_roll_rate(roll_forcing_cant(f, cna, D), delta, roll_damping(f, cna, D),
                             speed, D)
        assert p == pytest.approx(expected, rel=EXACT)


def test_zero_span_gives_zero():
    # FinSet needs span > 0, so take the limit: the strip integrals vanish with the span
    # (I2 ~ c r^2 s), and a caller's CNa_1 of a vanishing panel vanishes too.
    tiny, normal = fins(span=1e-9, sweep=0.0), fins()
    ratio = (roll_damping_barrowman_strip(tiny, 0.5, S, D)
             / roll_damping_barrowman_strip(normal, 0.5, S, D))
    assert 0.0 < ratio < 1e-7
    assert roll_damping(tiny, 0.0, D) == 0.0
    assert roll_forcing_cant(tiny, 0.0, D) == 0.0


def test_barrowman_strip_regimes_and_continuity():
    f = fins()
    i2 = 0.1 / 12 * ((0.2 + 0.24) * 0.01 + 4 * (0.2 + 0.16) * 0.1 * 0.049
                     + 6 * 0.28 * 0.049**2)
    unit = -2 * 4 * i2 / (S * D**2)     # C_l_p per unit section slope a0
    assert roll_damping_barrowman_strip(f, 0.6, S, D) == pytest.approx(
        unit * 2 * PI / math.sqrt(1 - 0.36), rel=EXACT)
    assert roll_damping_barrowman_strip(f, 2.0, S, D) == pytest.approx(
        unit * 4 / math.sqrt(3.0), rel=EXACT)
    for m in (STRIP_SUBSONIC_LIMIT, STRIP_SUPERSONIC_LIMIT):
        below, at, above = roll_damping_barrowman_strip(
            f, np.array([m - 1e-9, m, m + 1e-9]), S, D)
        # continuous: a step of 1e-9 in Mach moves the value by ~1e-9 relative (the slope
        # there is of order 1 per unit Mach)
        assert below == pytest.approx(at, rel=1e-7) and above == pytest.approx(at, rel=1e-7)
    mach = np.linspace(0.0, 3.0, 301)
    values = roll_damping_barrowman_strip(f, mach, S, D)
    assert values.shape == mach.shape and np.all(np.isfinite(values)) and np.all(values < 0)
    with pytest.raises(InputError):
        roll_damping_barrowman_strip(f, -0.1, S, D)


def test_steady_roll_rate_needs_negative_damping():
    with pytest.raises(InputError):
        steady_roll_rate(18.0, 0.01, 0.0, 100.0, D)
    with pytest.raises(InputError):
        steady_roll_rate(18.0, 0.01, np.array([-30.0, 1.0]), 100.0, D)


@settings(max_examples=30, deadline=None)
@given(k=st.floats(0.05, 20.0), cna=st.floats(0.5, 20.0), mach=st.floats(0.0, 3.0))
def test_scaling_all_lengths_leaves_derivatives_unchanged(k, cna, mach):
    base, scaled = fins(), fins(k=k)
    assert roll_forcing_cant(scaled, cna, k * D) == pytest.approx(
        roll_forcing_cant(base, cna, D), rel=EXACT)
    assert roll_damping(scaled, cna, k * D) == pytest.approx(roll_damping(base, cna, D),
                                                            rel=EXACT)
    assert roll_damping_barrowman_strip(scaled, mach, k * k * S, k * D) == pytest.approx(
        roll_damping_barrowman_strip(base, mach, S, D), rel=EXACT)
    # the dimensional roll rate at a given speed scales as 1/k (the helix angle p d/(2V) stays)
    cld, clp = roll_forcing_cant(base, cna, D), roll_damping(base, cna, D)
    p = steady_roll_rate(cld, 0.02, clp, 100.0, D)
    p_k = steady_roll_rate(roll_forcing_cant(scaled, cna, k * D), 0.02,
                           roll_damping(scaled, cna, k * D), 100.0, k * D)
    assert p_k == pytest.approx(p / k, rel=EXACT)


# -- slender-body interference in roll ----------------------------------------------------------
def test_slender_roll_of_a_plane_wing_is_half_the_independent_strips():
    """N = 2 without body: the rolling wing's antisymmetric slender load (potential jump
    (2/3)-moment of sin 2 theta) against two panels with the symmetric elliptic load: 1/2
    exactly, in forcing and in damping (the plate's apparent roll inertia pi s^4 / 8)."""
    f_cant, f_rate = roll_interference_slender_body(2, 0.0)
    assert f_cant == pytest.approx(0.5, rel=1e-9)
    assert f_rate == pytest.approx(0.5, rel=1e-9)


def test_slender_cruciform_against_adams_and_dugan():
    """NACA TN 2270 / Report 1088 (wing alone): a slender cruciform damps roll 62 % more than
    a plane slender wing of the same span (16/pi^2 = 1.6211) and rolls 53 % less per unit of
    differential incidence of its horizontal panels (rolling effectiveness, forcing over
    damping; the horizontal pair alone gives half the forcing of all four panels canted).
    The report prints two digits; the series is checked to 1e-3 against 16/pi^2."""
    plane_cant, plane_rate = roll_interference_slender_body(2, 0.0)
    cross_cant, cross_rate = roll_interference_slender_body(4, 0.0)
    damping_ratio = 4 * cross_rate / (2 * plane_rate)
    assert damping_ratio == pytest.approx(16 / PI**2, rel=1e-3)
    assert round(damping_ratio - 1, 2) == 0.62
    forcing_ratio = (4 * cross_cant / 2) / (2 * plane_cant)   # horizontal panels only
    effectiveness = forcing_ratio / damping_ratio
    assert round(1 - effectiveness, 2) == 0.53


def _series_factors(count, tau, terms=1500, points=3000):
    """The factors from the sine series of the potential jump itself (the docstring's
    A_n, P_n), summed to ``terms`` even harmonics with the 1/K tail removed (Richardson),
    Gauss-Legendre in xi: a slow but separate evaluation of the same theory."""
    b, a = 1.0 - tau, 1.0 + tau**count
    x, w = np.polynomial.legendre.leggauss(points)
    u = 0.5 * (x + 1)
    xi, d_xi = 1.0 - b * u * u, b * u * w          # xi = 1 - b u^2: smooth at the tip
    theta = np.arccos(np.clip((xi ** (count / 2) + tau**count * xi ** (-count / 2)) / a, -1, 1))
    n = 2.0 * np.arange(1, terms + 1)
    sines = np.sin(np.outer(n, theta))
    p_n, q_n = sines @ d_xi, sines @ (d_xi * xi)
    def total(k, f):
        return 8 / PI * count * np.sum((f / n)[:k])
    cant = 2 * total(terms, p_n * q_n) - total(terms // 2, p_n * q_n)
    rate = 2 * total(terms, q_n * q_n) - total(terms // 2, q_n * q_n)
    return (cant / (2 * count * (tau * PI * b * b / 4 + b**3 / 3)),
            rate / (2 * count * (tau * tau * PI * b * b / 4 + 2 * tau * b**3 / 3
                                 + PI * b**4 / 16)))


@pytest.mark.parametrize("count, tau", [(2, 0.2), (3, 0.5), (4, 0.35)])
def test_slender_roll_closed_form_kernel_against_the_series(count, tau):
    """The closed-form sum of the series (log kernel, quadrature) against the series summed
    term by term: within the series' own truncation error, 1e-3 (with a body the tail is
    1/K, which Richardson removes)."""
    got = roll_interference_slender_body(count, tau)
    want = _series_factors(count, tau)
    assert got == (pytest.approx(want[0], rel=1e-3), pytest.approx(want[1], rel=1e-3))


def test_slender_roll_quadrature_converges(monkeypatch):
    """Four times the quadrature points change the factors by less than 1e-9 (N <= 8; 1e-6
    for 16), also where the series would converge slowest (many fins, no body); the single plate
    from the axis (N = 1, tau = 0) gives 3 pi / 16 and 9 / 16."""
    from aerorep.aero import roll

    assert roll_interference_slender_body(1, 0.0) == (pytest.approx(3 * PI / 16, rel=1e-9),
                                                      pytest.approx(9 / 16, rel=1e-9))
    cases = [(n, t) for n in (1, 2, 4, 8, 16) for t in (0.0, 0.35, 0.95)]
    coarse = {c: roll.roll_interference_slender_body(*c) for c in cases}
    monkeypatch.setattr(roll, "_SLENDER_ROLL_POINTS", 4 * roll._SLENDER_ROLL_POINTS)
    roll._slender_roll_factors.cache_clear()
    try:
        for c, value in coarse.items():
            fine = roll.roll_interference_slender_body(*c)
            tol = 1e-9 if c[0] <= 8 else 1e-6
            assert value == (pytest.approx(fine[0], rel=tol), pytest.approx(fine[1], rel=tol)), c
    finally:
        roll._slender_roll_factors.cache_clear()


def test_slender_roll_factors_grow_with_the_body_and_fall_with_the_fin_count():
    """More body (tau up) makes each panel more like a panel on a wall, which lifts as half
    of the isolated wing: the factors rise to 1 at tau = 1, continuously across the switch to
    the linear end at tau = 0.999. More panels interfere more: at fixed tau, F falls with N."""
    taus = np.linspace(0.0, 1.0, 41)
    for n in (1, 2, 3, 4, 6, 8, 12):
        values = np.array([roll_interference_slender_body(n, float(t)) for t in taus])
        assert np.all(np.diff(values, axis=0) > 0.0), n
        assert values[-1] == pytest.approx([1.0, 1.0], rel=EXACT)
        below = np.array(roll_interference_slender_body(n, 0.999 - 1e-9))
        above = np.array(roll_interference_slender_body(n, 0.999 + 1e-9))
        assert above == pytest.approx(below, abs=1e-6)
    for tau in (0.0, 0.35, 0.7):
        by_count = np.array([roll_interference_slender_body(n, tau)
                             for n in (2, 3, 4, 6, 8, 12)])
        assert np.all(np.diff(by_count, axis=0) < 0.0), tau


@pytest.mark.parametrize("count, tau", [(0, 0.3), (2.5, 0.3), (True, 0.3), (4, -0.1),
                                        (4, 1.5), (4, math.nan), (4, "0.3")])
def test_slender_roll_refuses_bad_input(count, tau):
    with pytest.raises(InputError):
        roll_interference_slender_body(count, tau)


def test_roll_interference_over_mach():
    """Slender up to M 1; from the fin theory's supersonic start the slender reduction on
    the share phi only, F = 1 - (1 - F_slender) phi, with the same phi for forcing and
    damping (so F_delta / F_p is slender theory's at every Mach); a smoothstep between.
    Continuous, monotone, towards 1 (independent panels) at high Mach."""
    from aerorep.aero.fins import supersonic_start_mach

    fin = fins()
    slender = roll_interference_slender_body(fin.count, fin.body_radius / fin.semispan)
    start = supersonic_start_mach(fin)
    mach = np.linspace(0.0, 6.0, 601)
    f_cant, f_rate = roll_interference_factor(fin, mach)
    low, high = mach <= 1.0, mach >= start
    assert f_cant[low] == pytest.approx(slender[0], rel=EXACT)
    assert f_rate[low] == pytest.approx(slender[1], rel=EXACT)
    phi = roll_junction_cone_fraction(fin, mach)
    assert f_cant[high] == pytest.approx(1.0 - (1.0 - slender[0]) * phi[high], rel=EXACT)
    assert f_rate[high] == pytest.approx(1.0 - (1.0 - slender[1]) * phi[high], rel=EXACT)
    # one share for both: the steady roll rate's factor F_delta / F_p is slender theory's
    share_cant = (1.0 - f_cant) / (1.0 - slender[0])
    share_rate = (1.0 - f_rate) / (1.0 - slender[1])
    assert share_cant == pytest.approx(share_rate, rel=1e-12)
    assert np.all(np.diff(f_cant) >= 0.0) and np.all(np.diff(f_rate) >= 0.0)
    assert f_cant[-1] < 1.0 and f_cant[mach > 1.0].min() > slender[0]
    assert np.max(np.abs(np.diff(f_cant))) < 0.01  # no step anywhere on this grid
    with pytest.raises(InputError):
        roll_interference_factor(fin, -0.5)


def _cone_fraction_by_quadrature(fin, mach):
    """phi by adaptive quadrature of the chord inside x >= x_0 + beta y (the docstring)."""
    cr, ct, s, r = fin.root_chord, fin.tip_chord, fin.span, fin.body_radius
    if mach <= 1.0:
        return 1.0
    beta = math.sqrt(mach * mach - 1.0)
    t_le = fin.sweep / s
    x0 = min(0.0, (t_le + beta) * s)

    def chord(y):
        return cr + (ct - cr) * y / s

    def inside(y):
        x_le = t_le * y
        return max(0.0, x_le + chord(y) - max(x_le, x0 + beta * y))

    def refined(flag, a, b):  # bisect a change of flag(y) on [a, b] to round-off
        for _ in range(80):
            mid = 0.5 * (a + b)
            a, b = (mid, b) if flag(mid) == flag(a) else (a, mid)
        return 0.5 * (a + b)

    def flags(y):  # what changes at a kink of inside(y): which edge bounds it, and > 0
        return (x0 + beta * y > t_le * y, inside(y) > 0.0)

    ys = np.linspace(0.0, s, 2001)
    breaks = [refined(flags, a, b) for a, b in itertools.pairwise(ys) if flags(a) != flags(b)]
    num = quad(lambda y: inside(y) * (r + y), 0.0, s, limit=500, points=breaks or None,
               epsabs=0.0, epsrel=1e-12)[0]
    den = quad(lambda y: chord(y) * (r + y), 0.0, s, epsabs=0.0, epsrel=1e-12)[0]
    return num / den


@pytest.mark.parametrize("mach", [0.5, 1.0, 1.02, 1.3, 1.6, 2.0, 3.0, 4.5, 6.0])
@pytest.mark.parametrize("geometry", [
    {},                                                           # hpr_k650's swept trapezoid
    {"root": 0.2, "tip": 0.2, "sweep": 0.0},                      # rectangle
    {"root": 0.3, "tip": 0.0, "sweep": 0.3, "span": 0.15},        # delta, unswept trailing edge
    {"root": 0.1, "tip": 0.15, "sweep": -0.02, "span": 0.12},     # inverse taper, fwd sweep
    {"root": 0.1, "tip": 0.05, "sweep": -0.05, "span": 0.1},      # forward sweep
])
def test_cone_fraction_closed_form_against_quadrature(mach, geometry):
    fin = fins(**geometry)
    phi = float(roll_junction_cone_fraction(fin, mach))
    assert phi == pytest.approx(_cone_fraction_by_quadrature(fin, mach), rel=1e-8)


def test_cone_fraction_rectangle_by_hand():
    """Unswept rectangle c x s, no body, c >= beta s: the chord inside is c - beta y, so
    phi = 1 - 2 beta s / (3 c)."""
    c, s, mach = 0.3, 0.1, 2.0
    beta = math.sqrt(mach * mach - 1.0)
    fin = fins(root=c, tip=c, sweep=0.0, span=s, radius=1e-9)
    assert float(roll_junction_cone_fraction(fin, mach)) == pytest.approx(
        1.0 - 2.0 * beta * s / (3.0 * c), rel=1e-6)


def test_two_canted_panels_without_body_match_linear_theory():
    """Two panels, no body, differential cant: an incidence step at the root. Linear
    theory's conical solution inside the root's Mach cone gives (2/pi) arcsin(beta y / x)
    of the strip loading (the step's half-plane solution, doubled, less the uniform part);
    outside it, the strip loading. Weighted by y this is exactly F = 1 - phi / 2, the model
    with the slender plane wing's F_delta = 1/2, while the cone is closed by the trailing
    edge (c <= beta s)."""
    from scipy.integrate import dblquad

    c, s = 0.1, 0.2
    fin = fins(count=2, root=c, tip=c, sweep=0.0, span=s, radius=1e-9)
    for mach in (1.5, 2.0, 3.0):
        beta = math.sqrt(mach * mach - 1.0)
        assert c <= beta * s
        deficit = dblquad(lambda y, x, b=beta: y * (1.0 - 2.0 / PI * math.asin(min(b * y / x, 1.0))),
                          0.0, c, 0.0, lambda x, b=beta: x / b, epsabs=0.0, epsrel=1e-10)[0]
        exact = 1.0 - deficit / (c * s * s / 2.0)
        f_cant = float(roll_interference_factor(fin, mach)[0])
        assert f_cant == pytest.approx(exact, rel=1e-6), mach


def test_cone_fraction_limits():
    """1 up to M 1 and while beta <= tan(LE sweep), and for a forward-swept panel at every
    M <= 1 (its tip leading edge lies ahead of the root); falls monotonically towards 0 as
    the cone narrows; continuous in Mach."""
    mach = np.linspace(0.0, 6.0, 3001)
    for geometry in ({}, {"sweep": -0.05}, {"sweep": 0.0, "tip": 0.2}):
        fin = fins(**geometry)
        phi = roll_junction_cone_fraction(fin, mach)
        t_le = fin.sweep / fin.span
        held = (mach <= 1.0) | (np.sqrt(np.maximum(mach**2 - 1.0, 0.0)) <= t_le)
        assert phi[held] == pytest.approx(1.0, rel=EXACT)
        assert np.all(np.diff(phi) <= 1e-15)
        assert np.max(np.abs(np.diff(phi[mach > 1.05]))) < 1e-2  # 0.002 Mach steps
    assert float(roll_junction_cone_fraction(fins(), 1e4)) < 1e-3
    assert np.shape(roll_junction_cone_fraction(fins(), [[1.5, 2.0]])) == (1, 2)


@pytest.mark.parametrize("bad", [-0.1, math.nan, math.inf])
def test_cone_fraction_refuses_bad_mach(bad):
    with pytest.raises(InputError):
        roll_junction_cone_fraction(fins(), bad)


def test_cone_fraction_refuses_a_non_fin():
    with pytest.raises(InputError):
        roll_junction_cone_fraction("fins", 2.0)


def test_build_up_applies_the_roll_interference_but_not_to_openrocket():
    """Cl_delta and Cl_p of the aerorep set are the strip integrals times the factors; the
    OpenRocket-compatible set keeps its independent strips."""
    from aerorep.aero import fins as fin_aero
    from aerorep.aero.buildup import build_coefficients
    from aerorep.io.load import load

    vehicle = load("vehicles/hpr_k650.yaml")
    fin = vehicle.fins[0]
    mach = np.array([0.5, 1.2, 2.5])
    s_ref, d_ref = vehicle.reference_area, vehicle.reference_diameter
    for method_set, fin_method in (("aerorep", "aerorep"), ("openrocket", "openrocket")):
        table = build_coefficients(vehicle, mach=mach, alpha=[0.0], method_set=method_set)
        frame = table.frame
        panel = fin_aero.panel_normal_force_slope(fin, mach, s_ref, method=fin_method)
        f_cant, f_rate = (roll_interference_factor(fin, mach) if method_set == "aerorep"
                          else (1.0, 1.0))
        assert frame["Cl_delta"].to_numpy() == pytest.approx(
            roll_forcing_cant(fin, panel, d_ref) * f_cant, rel=1e-12)
        assert frame["Cl_p"].to_numpy() == pytest.approx(
            roll_damping(fin, panel, d_ref) * f_rate, rel=1e-12)
        # the factors are in the table, for the reader of the build-up
        assert frame["F_roll_cant_0"].to_numpy() == pytest.approx(
            np.broadcast_to(f_cant, mach.shape), rel=1e-12)
        assert frame["F_roll_rate_0"].to_numpy() == pytest.approx(
            np.broadcast_to(f_rate, mach.shape), rel=1e-12)
        assert table.unit("F_roll_cant_0") == "-"
        assert "F_roll_rate_0" in table.slopes().columns
