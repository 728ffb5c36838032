"""Fin normal force and centre of pressure (aerorep.aero.fins) against closed forms and limits.

Tolerances: closed forms evaluated in floating point are checked to rel 1e-12
(round-off); the tip-cone quadrature is spectral and reproduces its closed
forms to 1e-12; independent scipy quadratures are trusted to 1e-8. Other
tolerances carry their reason beside them.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import dblquad

from aerorep.aero import fins
from aerorep.errors import InputError, OutOfRangeError
from aerorep.vehicle.geometry import FinSet

PI = math.pi
ROUND = 1e-12


def _fin(count=4, root=0.1, tip=0.1, span=0.1, sweep=0.0, le=1.0, radius=0.05):
    return FinSet(count=count, root_chord=root, tip_chord=tip, span=span, sweep=sweep,
                  thickness=0.003, profile="flat", leading_edge=le, body_radius=radius)


def _alpha_iii(count):
    """Estes Alpha III of OpenRocket's unit tests (/work/shared/reference/alpha-iii/CASE.md)."""
    return _fin(count=count, root=0.050, tip=0.030, span=0.050, sweep=0.020, le=0.220,
                radius=0.012)


ALPHA_S = PI * 0.012**2
RECT = _fin()                                   # A = 2, unswept, untapered
TAPERED = _fin(root=0.12, tip=0.05, span=0.08, sweep=0.05)  # swept LE, forward-swept TE
DELTA = _fin(root=0.1, tip=0.0, span=0.1, sweep=0.1)        # unswept trailing edge


def _per_area(fin, mach, method="aerorep"):
    """C_L_alpha of the two-panel wing on its own area."""
    return fins.panel_normal_force_slope(fin, mach, fin.planform_area, method=method)


# -- subsonic ----------------------------------------------------------------------------------
def test_diederich_at_mach_zero_by_hand():
    """Rectangular panel, A = 2 s^2 / A_panel = 2: C_L_alpha = 2 pi A / (2 + sqrt(4 + A^2))
    = 4 pi / (2 + 2 sqrt 2) = 2.60258...; both methods (they coincide at M = 0)."""
    by_hand = 4.0 * PI / (2.0 + 2.0 * math.sqrt(2.0))
    assert by_hand == pytest.approx(2.602581, abs=1e-6)
    for method in fins.FIN_METHODS:
        assert float(_per_area(RECT, 0.0, method)) == pytest.approx(by_hand, rel=ROUND)


def test_helmbold_diederich_equals_barrowman_form_at_mach_zero_with_sweep():
    """At M = 0 DATCOM's A^2 (beta^2 + tan^2) equals Barrowman's (beta A / cos)^2."""
    a = TAPERED.aspect_ratio
    gamma = TAPERED.midchord_sweep_angle
    barrowman = 2 * PI * a / (2 + math.sqrt(4 + (a / math.cos(gamma)) ** 2))
    assert float(fins.panel_lift_slope_helmbold_diederich(TAPERED, 0.0)) == pytest.approx(
        barrowman, rel=ROUND)
    assert float(_per_area(TAPERED, 0.0, "openrocket")) == pytest.approx(barrowman, rel=ROUND)


def test_subsonic_two_dimensional_limit():
    """A -> infinity: 2 pi / beta, the compressible thin-airfoil slope; with A = 1e5 the
    finite-span correction is about 2 / (beta A) = 3e-5, hence rel 1e-4."""
    wide = _fin(root=0.1, tip=0.1, span=5000.0)
    for m in (0.0, 0.5, 0.8):
        beta = math.sqrt(1 - m * m)
        assert float(_per_area(wide, m)) == pytest.approx(2 * PI / beta, rel=1e-4)


def test_smallest_span_gives_no_lift():
    """Span 1e-9 m (FinSet needs > 0): on a fixed S the lift vanishes with the span, like
    s^2 subsonically (pi A / 2 * A_panel / S) and like the area c s supersonically (strip
    theory), so ~1e-8 at most here and ten times less at a ten times smaller span."""
    mach = np.linspace(0.0, 6.0, 61)
    for method in fins.FIN_METHODS:
        small = fins.fin_set_normal_force_slope(_fin(span=1e-9), mach, 0.01, method=method)
        smaller = fins.fin_set_normal_force_slope(_fin(span=1e-10), mach, 0.01, method=method)
        assert np.all(np.isfinite(small))
        assert np.max(np.abs(small)) < 5e-8
        assert np.all(np.abs(smaller) <= 0.1 * np.abs(small) * (1 + 1e-9))


# -- supersonic --------------------------------------------------------------------------------
@pytest.mark.parametrize("mach", [1.2, 1.25, 1.3, 1.5, 2.0, 3.0, 4.63, 6.0])
def test_rectangular_panel_is_14_2_8(mach):
    """(14.2-8): C_L_alpha = (4/beta)(1 - 1/(2 beta A)), exact in linear theory for
    beta A >= 1; M 1.2 to 1.3 (beta A = 1.33 to 1.66) has the tip cone crossing the
    root onto the mirror panel."""
    beta = math.sqrt(mach * mach - 1)
    a = RECT.aspect_ratio
    assert mach >= fins.supersonic_start_mach(RECT)
    expected = 4 / beta * (1 - 1 / (2 * beta * a))
    assert float(_per_area(RECT, mach)) == pytest.approx(expected, rel=ROUND)


@pytest.mark.parametrize("mach", [1.5, 2.0, 3.0, 6.0])
def test_rectangular_center_of_pressure_is_naca_1307_eq_63(mach):
    """NACA 1307 eq. (63) with its exact constant 2/3: x_cp / c = (A beta - 2/3)/(2 A beta - 1)."""
    beta = math.sqrt(mach * mach - 1)
    a = RECT.aspect_ratio
    x = (float(fins.fin_center_of_pressure(RECT, mach)) - RECT.leading_edge) / RECT.root_chord
    assert x == pytest.approx((a * beta - 2 / 3) / (2 * a * beta - 1), rel=ROUND)


def test_supersonic_two_dimensional_limit():
    """(14.2-7): 4/beta as A -> infinity; the tip loss 1/(2 beta A) is 1e-5 at A = 1e5."""
    wide = _fin(root=0.1, tip=0.1, span=5000.0)
    for m in (1.5, 2.0, 5.0):
        assert float(_per_area(wide, m)) == pytest.approx(4 / math.sqrt(m * m - 1), rel=2e-5)


def test_delta_with_supersonic_edges_is_two_dimensional():
    """A delta with supersonic edges has exactly 4/beta (Puckett & Stewart 1947): no tip chord,
    no tip-cone loss."""
    for m in (2.0, 3.0, 6.0):
        assert m >= fins.supersonic_start_mach(DELTA)
        assert float(_per_area(DELTA, m)) == pytest.approx(4 / math.sqrt(m * m - 1), rel=ROUND)


@pytest.mark.parametrize("mach", [1.6, 3.0])
def test_tip_cone_loss_against_direct_quadrature(mach):
    """The deficit 1 - (2/pi) asin(sqrt(beta d / x')) integrated directly over the panel pair
    (dblquad, independent of the closed-form strips and the mirror bookkeeping)."""
    fin = TAPERED
    beta = math.sqrt(mach * mach - 1)
    s, ct = fin.span, fin.tip_chord
    t_te = (fin.sweep + ct - fin.root_chord) / s

    def te(d):  # trailing edge behind the tip leading edge, panel then mirror panel
        return ct - t_te * d if d <= s else ct + t_te * (d - 2 * s)

    def deficit(x, d):
        return 1 - (2 / PI) * math.asin(math.sqrt(min(beta * d / x, 1.0)))

    area, _ = dblquad(lambda x, d: deficit(x, d), 0, 2 * s, lambda d: beta * d,
                      lambda d: max(te(d), beta * d), epsabs=1e-13, epsrel=1e-10)
    moment, _ = dblquad(lambda x, d: x * deficit(x, d), 0, 2 * s, lambda d: beta * d,
                        lambda d: max(te(d), beta * d), epsabs=1e-15, epsrel=1e-10)
    got_area, got_moment = fins._tip_cone_loss(fin, beta)
    assert float(got_area) == pytest.approx(area, rel=1e-8)
    assert float(got_moment) == pytest.approx(moment, rel=1e-8)


def _evvard_lift_slope(fin, mach):
    """C_L_alpha of the two-panel wing in forward flow by Evvard's method (NACA Report 951).

    Independent of the tip-cone strips: the upper-surface potential at P = (x, y) is
    (U alpha / pi) I, I the integral of 1 / sqrt((x - xi)^2 - beta^2 (y - eta)^2) over the
    wing inside P's forward Mach cone less, at each tip, the area between the tip and the
    Mach line reflected from where P's forward Mach line meets it (the diaphragm). The
    eta-integral is an arcsine; a strip carries (4/pi) I at its trailing edge. Panels
    span eta in [0, 2s], root at eta = s. Valid (asserted) for supersonic edges, a
    leading edge swept back or unswept, and c_r <= 2 s beta, so that the two tips'
    cancelled areas never overlap (each is clipped separately here).
    """
    from scipy.integrate import quad

    beta = math.sqrt(mach * mach - 1.0)
    s, cr, ct = fin.span, fin.root_chord, fin.tip_chord
    t_le, t_te = fin.sweep / s, (fin.sweep + ct - cr) / s
    assert t_le >= 0.0 and cr <= 2.0 * s * beta and max(t_le, abs(t_te)) < beta

    def inner(xi, x, y):
        u = x - xi
        lo, hi = y - u / beta, y + u / beta
        if t_le > 0.0:
            lo, hi = max(lo, s - xi / t_le), min(hi, s + xi / t_le)
        lo, hi = max(lo, 0.0, (x - beta * y - xi) / beta), min(
            hi, 2 * s, 2 * s - (x - beta * (2 * s - y) - xi) / beta)
        if hi <= lo or u <= 0.0:
            return 0.0
        return (math.asin(min(1.0, beta * (hi - y) / u))
                - math.asin(max(-1.0, beta * (lo - y) / u))) / beta

    def strip(y):
        x = cr + t_te * abs(y - s)
        kinks = sorted({p for p in (x - beta * y, x - beta * (2 * s - y), t_le * abs(y - s))
                        if 0.0 < p < x})
        value = quad(inner, 0.0, x, args=(x, y), points=kinks or None, limit=200,
                     epsrel=1e-9)[0]
        return 4.0 / PI * value

    lift = quad(strip, 0.0, 2 * s, points=[s], limit=100, epsrel=1e-8)[0]
    return lift / (2.0 * fin.planform_area)


@pytest.mark.parametrize("geometry, mach, error, tol", [
    # clipped delta, unswept trailing edge (the Arcas Robin fin): exact by reversed flow
    ({"root": 0.0859, "tip": 0.0550, "span": 0.0534, "sweep": 0.0309}, 1.5, 0.0, 1e-6),
    ({"root": 0.0859, "tip": 0.0550, "span": 0.0534, "sweep": 0.0309}, 2.3, 0.0, 1e-6),
    # unswept leading edge, swept trailing edge: exact in forward flow
    ({"root": 0.10, "tip": 0.06, "span": 0.1, "sweep": 0.0}, 1.6, 0.0, 1e-6),
    # 30 deg parallelogram: both approximate; the weighted mean is 3.46 % low at M 1.6,
    # the figure the docstring of panel_lift_slope_ackeret_tip_cone quotes
    ({"root": 0.10, "tip": 0.10, "span": 0.1, "sweep": 0.1 * math.tan(math.radians(30))}, 1.6,
     -0.0346, 5e-4),
])
def test_supersonic_lift_against_evvard_source_solution(geometry, mach, error, tol):
    """Linear-theory C_L_alpha of trapezoids with supersonic edges against Evvard's
    forward-flow solution, integrated independently (reference values: forward-flow strips
    alone were 14.5 % high for the clipped delta at M 1.5)."""
    fin = _fin(**geometry)
    assert mach >= fins.supersonic_start_mach(fin)
    expected = _evvard_lift_slope(fin, mach)
    assert float(_per_area(fin, mach)) / expected - 1.0 == pytest.approx(error, abs=tol)


def test_near_delta_is_a_delta():
    """A delta given by its sweep angle misses sweep = c_r in floating point, and a token
    tip chord is no tip: within 0.1 % of the root chord both take the delta's theory."""
    plain = _fin(root=0.2, tip=0.0, span=0.05, sweep=0.2)
    nearly = _fin(root=0.2, tip=1e-6, span=0.05, sweep=0.2 * (1 - 2e-4))
    for m in (1.2, 2.0):
        assert float(_per_area(nearly, m)) == pytest.approx(float(_per_area(plain, m)), rel=1e-3)
    assert fins.supersonic_start_mach(nearly) == pytest.approx(1.2, rel=ROUND)


def test_delta_linear_theory_limits():
    """A delta with an unswept trailing edge, tan(eps) = s / c_r = 0.5 (A = 4 tan eps = 2):
    slender-wing theory pi A / 2 as M -> 1 (E(k -> 1) = 1); 4/beta from the sonic leading
    edge (beta tan eps = 1, M = sqrt 5), continuous there, where linear theory's d/dbeta
    halves: -2 tan^2 eps below (d(k^2)/dbeta with E ~ (pi/2)(1 - k^2/4)) against -4/beta^2
    above; the load centroid 2/3 c_r behind the apex from M 1.2 (conical loading)."""
    fin = _fin(root=0.2, tip=0.0, span=0.1, sweep=0.2)
    tan_eps = 0.5
    assert fin.aspect_ratio == pytest.approx(4 * tan_eps, rel=ROUND)
    near_one = float(fins.panel_lift_slope_delta_stewart(fin, 1.0 + 1e-9))
    assert near_one == pytest.approx(PI * fin.aspect_ratio / 2, rel=1e-6)
    sonic = math.sqrt(1 + 1 / tan_eps**2)
    h = 1e-6
    beta = math.sqrt(sonic**2 - 1)

    def slope_in_beta(b):
        return float(fins.panel_lift_slope_delta_stewart(fin, math.sqrt(1 + b * b)))

    assert slope_in_beta(beta) == pytest.approx(4 / beta, rel=1e-12)
    below = (slope_in_beta(beta - h) - slope_in_beta(beta - 2 * h)) / h
    above = (slope_in_beta(beta + 2 * h) - slope_in_beta(beta + h)) / h
    assert below == pytest.approx(-2 * tan_eps**2, rel=1e-4)
    assert above == pytest.approx(-4 * tan_eps**2, rel=1e-4)
    assert fins.supersonic_start_mach(fin) == pytest.approx(1.2, rel=ROUND)
    for m in (1.2, 1.5, 3.0):
        assert float(fins.fin_center_of_pressure(fin, m)) == pytest.approx(
            fin.leading_edge + 2 / 3 * fin.root_chord, rel=ROUND)
        assert float(_per_area(fin, m)) == pytest.approx(
            float(fins.panel_lift_slope_delta_stewart(fin, m)), rel=ROUND)
    with pytest.raises(InputError):
        fins.panel_lift_slope_delta_stewart(TAPERED, 2.0)
    with pytest.raises(OutOfRangeError):
        fins.panel_lift_slope_delta_stewart(fin, 0.9)


def test_supersonic_lift_is_reversible():
    """The reverse-flow theorem (Brown, NACA Report 986): the wing flown backwards (leading
    and trailing edges exchanged, tan Lambda_LE' = -tan Lambda_TE) has the same lift."""
    fin = TAPERED
    reversed_fin = _fin(root=fin.root_chord, tip=fin.tip_chord, span=fin.span,
                        sweep=fin.root_chord - fin.sweep - fin.tip_chord)
    assert math.tan(reversed_fin.leading_edge_sweep_angle) == pytest.approx(
        -math.tan(fin.trailing_edge_sweep_angle), rel=ROUND)
    for mach in (2.0, 3.0):
        assert float(fins.panel_lift_slope_ackeret_tip_cone(reversed_fin, mach)) == pytest.approx(
            float(fins.panel_lift_slope_ackeret_tip_cone(fin, mach)), rel=ROUND)


def test_supersonic_start_mach():
    """1.2 for unswept edges; 1.2 / cos(Lambda_LE) for a swept LE; the tip-cone condition
    sqrt(1 + (c_t / 2s)^2) for a low-aspect-ratio rectangle (A = 0.5 -> M = sqrt 5)."""
    assert fins.supersonic_start_mach(RECT) == pytest.approx(1.2, rel=ROUND)
    swept = _fin(root=0.1, tip=0.05, span=0.1, sweep=0.05)  # TE unswept, tan(LE) = 0.5
    assert fins.supersonic_start_mach(swept) == pytest.approx(1.2 * math.sqrt(1.25), rel=ROUND)
    stubby = _fin(root=0.2, tip=0.2, span=0.05)
    assert stubby.aspect_ratio == pytest.approx(0.5)
    assert fins.supersonic_start_mach(stubby) == pytest.approx(math.sqrt(5.0), rel=ROUND)


def test_strip_theory_needs_supersonic_edges():
    """Tan(Lambda_LE) = 0.5: the leading edge is subsonic up to M sqrt(1.25) = 1.118."""
    swept = _fin(root=0.1, tip=0.05, span=0.1, sweep=0.05)
    with pytest.raises(OutOfRangeError):
        fins.panel_lift_slope_ackeret_tip_cone(swept, 1.1)
    assert np.isfinite(float(fins.panel_lift_slope_ackeret_tip_cone(swept, 1.12)))


def test_busemann_coefficients_at_beta_one():
    """M = sqrt 2 (beta = 1): K1 = 2, K2 = (2.4 * 4 - 4)/4 = 1.4,
    K3 = (2.4 * 16 - 10.88 * 8 + 24 * 4 + 8)/6 = 55.36/6."""
    k1, k2, k3 = fins.busemann_coefficients(math.sqrt(2.0))
    assert float(k1) == pytest.approx(2.0, rel=ROUND)
    assert float(k2) == pytest.approx(1.4, rel=ROUND)
    assert float(k3) == pytest.approx(55.36 / 6, rel=1e-11)


def test_shock_detachment_angle():
    """NACA 1135 chart 2: theta_max = 22.97 deg at M 2, 45.58 deg as M -> infinity (air);
    read to 0.01 deg."""
    assert math.degrees(float(fins.shock_detachment_angle(2.0))) == pytest.approx(22.97, abs=0.01)
    assert math.degrees(float(fins.shock_detachment_angle(1e4))) == pytest.approx(45.58, abs=0.01)
    assert float(fins.shock_detachment_angle(1.0)) == pytest.approx(0.0, abs=1e-12)


# -- continuity and the transonic bridge -------------------------------------------------------
FINE = np.linspace(0.0, 6.0, 60001)  # dM = 1e-4


@pytest.mark.parametrize("fin", [RECT, TAPERED, DELTA, _alpha_iii(4)], ids=["rect", "tapered",
                                                                            "delta", "alpha3"])
def test_aerorep_is_smooth_in_mach(fin):
    """No jump at any Mach and a continuous first derivative: with dM = 1e-4 a C1 function
    changes by O(dM) per step and its first differences by O(dM^2) (1e-8 scale); a jump of
    1e-3 in value or a kink of 1e-3 in slope would show up 100 times larger. A delta's
    linear theory has one kink, at the sonic leading edge (test_delta_linear_theory_limits):
    its slope is checked away from it."""
    sonic = 1.0 / math.cos(fin.leading_edge_sweep_angle) if fin.tip_chord == 0.0 else None
    smooth = np.ones(FINE.size - 2, dtype=bool)
    if sonic is not None:
        smooth = np.abs(FINE[1:-1] - sonic) > 2e-4
    for values in (_per_area(fin, FINE), fins.fin_center_of_pressure(fin, FINE) / fin.root_chord):
        assert np.all(np.isfinite(values))
        step = np.abs(np.diff(values)) / np.max(np.abs(values))
        assert step.max() < 2e-4
        curvature = np.abs(np.diff(values, 2)) / np.max(np.abs(values))
        assert curvature[smooth].max() < 1e-5


@pytest.mark.parametrize("fin", [RECT, TAPERED, _alpha_iii(4)], ids=["rect", "tapered", "alpha3"])
def test_aerorep_c1_at_the_bridge_ends(fin):
    """At M 0.8 and at the supersonic start the two sides, extrapolated linearly to the joint
    from steps h = 1e-6, agree in value to rel 1e-8 (the extrapolation error is h^2 f'') and
    in slope to 1e-4 of the scale (one-sided differences err by h f'', and the bridge's end
    slope is itself a second-order difference of step 1e-5)."""
    h = 1e-6
    for m0 in (fins.TRANSONIC_MACH[0], fins.supersonic_start_mach(fin)):
        for f in (lambda m: _per_area(fin, m), lambda m: fins.fin_center_of_pressure(fin, m)):
            left = f(np.array([m0 - 2 * h, m0 - h]))
            right = f(np.array([m0 + h, m0 + 2 * h]))
            at_left = left[1] + (left[1] - left[0])
            at_right = right[0] - (right[1] - right[0])
            assert at_right == pytest.approx(at_left, rel=1e-8)
            slope_left = (left[1] - left[0]) / h
            slope_right = (right[1] - right[0]) / h
            scale = max(abs(slope_left), abs(float(f(m0))))
            assert abs(slope_right - slope_left) < 1e-4 * scale


@pytest.mark.parametrize("method", fins.FIN_METHODS)
def test_finite_at_mach_one_and_at_the_boundaries(method):
    fin = _alpha_iii(4)
    marks = np.array([0.0, 0.5, 0.8, 0.9, 1.0, 1.5, 2.0, fins.supersonic_start_mach(fin), 4.95,
                      6.0])
    for values in (fins.fin_set_normal_force_slope(fin, marks, ALPHA_S, method=method),
                   fins.fin_center_of_pressure(fin, marks, method=method),
                   fins.fin_set_normal_force(fin, marks, 0.2, ALPHA_S, method=method)):
        assert np.all(np.isfinite(values))
        assert np.all(values > 0)


def test_openrocket_transonic_quartic_is_c1():
    """OpenRocket's polynomial matches value and slope at M 0.9 and 1.5 (alpha = 0): both sides
    extrapolated to the joint agree to rel 1e-8, slopes to 1e-3 (one-sided differences, 1e-6)."""
    fin = _alpha_iii(4)
    h = 1e-6
    for m0 in fins.OPENROCKET_FIN_MACH:
        v = _per_area(fin, np.array([m0 - 2 * h, m0 - h, m0 + h, m0 + 2 * h]), "openrocket")
        assert v[2] - (v[3] - v[2]) == pytest.approx(v[1] + (v[1] - v[0]), rel=1e-8)
        if m0 == fins.OPENROCKET_FIN_MACH[0]:  # at 1.5 OpenRocket's slope is K1's only
            assert (v[3] - v[2]) / h == pytest.approx((v[1] - v[0]) / h, rel=1e-3)


# -- OpenRocket's Alpha III ------------------------------------------------------------------
@pytest.mark.parametrize("count, expected", [(3, 24.146933), (4, 32.195911)])
def test_alpha_iii_openrocket_fin_normal_force(count, expected):
    """OpenRocket's unit-test values at M 0.3 (fins with 1 + r/(s + r)): rel 1e-6, since the
    formula is OpenRocket's closed form (its strip-averaged cos(Lambda_c) is exact for a
    straight mid-chord line); the brief allows 1 %."""
    from aerorep.aero.interference import barrowman_interference_factor
    fin = _alpha_iii(count)
    k = barrowman_interference_factor(fin.body_radius, fin.span)
    got = float(fins.fin_set_normal_force_slope(fin, 0.3, ALPHA_S, method="openrocket")) * k
    assert got == pytest.approx(expected, rel=1e-6)


def test_alpha_iii_openrocket_fin_center_of_pressure():
    """0.0193484 m aft of the root LE; aerorep's exact MAC gives 0.019375 m, OpenRocket's
    48-strip MAC 0.14 % less: rel 2e-3 (the brief allows 1 %)."""
    fin = _alpha_iii(3)
    for method in fins.FIN_METHODS:
        x = float(fins.fin_center_of_pressure(fin, 0.3, method=method)) - fin.leading_edge
        assert x == pytest.approx(0.0193484, rel=2e-3)


def test_alpha_iii_aerorep_close_to_openrocket_subsonically():
    """At M 0.3 the Helmbold-Diederich form differs from Barrowman's only in how sweep and
    compressibility combine (A^2 (beta^2 + tan^2) against A^2 beta^2 / cos^2): 0.07 % here."""
    for count in (3, 4):
        fin = _alpha_iii(count)
        a = fins.fin_set_normal_force_slope(fin, 0.3, ALPHA_S)
        o = fins.fin_set_normal_force_slope(fin, 0.3, ALPHA_S, method="openrocket")
        assert float(a) == pytest.approx(float(o), rel=2e-3)


@pytest.mark.parametrize("count", [1, 2])
def test_alpha_iii_one_or_two_fins_edge_on(count):
    """OpenRocket's test flies 1 or 2 fins edge-on (roll 0): no fin lift (its 2.0 is the nose).
    Broadside (default roll pi/2) each panel counts fully."""
    fin = _alpha_iii(count)
    panel = fins.panel_normal_force_slope(fin, 0.3, ALPHA_S, method="openrocket")
    edge_on = fins.fin_set_normal_force_slope(fin, 0.3, ALPHA_S, method="openrocket", roll=0.0)
    broadside = fins.fin_set_normal_force_slope(fin, 0.3, ALPHA_S, method="openrocket")
    assert float(edge_on) == pytest.approx(0.0, abs=1e-12)
    assert float(broadside) == pytest.approx(count * float(panel), rel=ROUND)


# -- OpenRocket's centre of pressure and supersonic terms ---------------------------------------
def test_openrocket_cp_polynomial_matches_its_hard_coded_coefficients():
    """FinSetCalc.calculatePoly() hard-codes the quintic's coefficients (6 significant digits);
    solving the same six conditions agrees to 5e-5 of the MAC (2.2e-5 found, near M 2)."""
    ar = _alpha_iii(3).aspect_ratio
    denom = (1 - 3.4641 * ar) ** 2
    poly = [9.16049 * (-0.588838 + ar) * (-0.20624 + ar) / denom,
            -31.6049 * (-0.705375 + ar) * (-0.198476 + ar) / denom,
            55.3086 * (-0.711482 + ar) * (-0.196772 + ar) / denom,
            -39.5062 * (-0.72074 + ar) * (-0.194245 + ar) / denom,
            12.8395 * (-0.725688 + ar) * (-0.19292 + ar) / denom,
            -1.58025 * (-0.728769 + ar) * (-0.192105 + ar) / denom]
    mach = np.linspace(0.51, 1.99, 50)
    expected = sum(c * mach**k for k, c in enumerate(poly))
    got = fins.center_of_pressure_fraction_openrocket(_alpha_iii(3), mach)
    assert np.max(np.abs(got - expected)) < 5e-5


def test_openrocket_cp_limits():
    fin = _alpha_iii(3)
    frac = fins.center_of_pressure_fraction_openrocket(fin, np.array([0.0, 0.5, 2.0, 3.0]))
    assert frac[0] == frac[1] == 0.25
    for i, m in ((2, 2.0), (3, 3.0)):
        x = fin.aspect_ratio * math.sqrt(m * m - 1)
        assert frac[i] == pytest.approx((x - 0.67) / (2 * x - 1), rel=ROUND)


def test_openrocket_cp_pole_is_reported():
    """A = 0.2 puts OpenRocket's classic formula's pole A beta = 0.5 at M 2.69 (issue #3196)."""
    low = _fin(root=0.1, tip=0.1, span=0.01)
    assert low.aspect_ratio == pytest.approx(0.2)
    with pytest.raises(OutOfRangeError):
        fins.fin_center_of_pressure(low, np.linspace(2.0, 3.0, 11), method="openrocket")


def test_openrocket_supersonic_linear_term_is_one_surface():
    """OpenRocket's K1 = 2/beta is one surface's Ackeret pressure: half of (14.2-7). On a table
    node (M 3.0) exact; between nodes the linear interpolation of 2/beta errs by < 0.1 %."""
    fin = RECT
    node = float(fins._OR_TABLE_MACH[15])
    assert node == pytest.approx(3.0, abs=1e-12)
    assert float(_per_area(fin, node, "openrocket")) == pytest.approx(
        2 / math.sqrt(node * node - 1), rel=ROUND)
    assert float(_per_area(fin, 3.05, "openrocket")) == pytest.approx(
        2 / math.sqrt(3.05**2 - 1), rel=1e-3)
    assert float(_per_area(fin, 9.0, "openrocket")) == pytest.approx(
        float(_per_area(fin, 4.9, "openrocket")), rel=ROUND)  # held beyond the table


# -- many fins ---------------------------------------------------------------------------------
def test_many_fin_factor():
    """MIL-HDBK-762: 6 and 8 fins give 1.37 and 1.62 times four; OpenRocket's rounded table
    0.948, 0.913, 0.854, 0.810 to its 3 digits (abs 5e-4); 0.75 beyond eight."""
    assert fins.many_fin_factor(1) == fins.many_fin_factor(3) == fins.many_fin_factor(4) == 1.0
    for n, rounded in ((5, 0.948), (6, 0.913), (7, 0.854), (8, 0.810)):
        assert fins.many_fin_factor(n) == pytest.approx(rounded, abs=5e-4)
    assert 6 / 2 * fins.many_fin_factor(6) == pytest.approx(1.37 * 2, rel=ROUND)
    assert 8 / 2 * fins.many_fin_factor(8) == pytest.approx(1.62 * 2, rel=ROUND)
    assert fins.many_fin_factor(12) == 0.75
    for bad in (0, -1, 2.5, True):
        with pytest.raises(InputError):
            fins.many_fin_factor(bad)


@pytest.mark.parametrize("count", [3, 4, 6, 8])
@pytest.mark.parametrize("method", fins.FIN_METHODS)
def test_fin_set_is_half_n_panels_times_factor(count, method):
    """Sum of sin^2(roll + 2 pi k/N) = N/2 for N >= 3 at any roll angle."""
    fin = _alpha_iii(count)
    mach = np.array([0.3, 1.0, 2.5])
    panel = fins.panel_normal_force_slope(fin, mach, ALPHA_S, method=method)
    for roll in (0.0, 0.3, math.pi / 2):
        total = fins.fin_set_normal_force_slope(fin, mach, ALPHA_S, method=method, roll=roll)
        direct = sum(math.sin(roll + 2 * PI * k / count) ** 2 for k in range(count))
        assert direct == pytest.approx(count / 2, rel=1e-12)
        np.testing.assert_allclose(total, count / 2 * fins.many_fin_factor(count) * panel,
                                   rtol=ROUND)


# -- C_N(alpha) --------------------------------------------------------------------------------
@pytest.mark.parametrize("method", fins.FIN_METHODS)
def test_normal_force_is_slope_times_alpha_at_small_alpha(method):
    """C_N / alpha -> C_N_alpha: aerorep's third-order term is O(alpha^2) = 1e-12 relative at
    alpha 1e-6 (rel 1e-9 allowed); OpenRocket's K2 term is O(alpha): (K2/K1) alpha < 1e-5."""
    fin = _alpha_iii(4)
    mach = np.array([0.3, 0.95, 1.0, 1.2, 1.5, 2.0, 4.0, 6.0])
    slope = fins.fin_set_normal_force_slope(fin, mach, ALPHA_S, method=method)
    cn = fins.fin_set_normal_force(fin, mach, 1e-6, ALPHA_S, method=method)
    np.testing.assert_allclose(cn / 1e-6, slope, rtol=1e-9 if method == "aerorep" else 1e-5)
    assert np.all(fins.fin_set_normal_force(fin, mach, 0.0, ALPHA_S, method=method) == 0.0)
    np.testing.assert_allclose(fins.fin_set_normal_force(fin, mach, -0.1, ALPHA_S, method=method),
                               -fins.fin_set_normal_force(fin, mach, 0.1, ALPHA_S, method=method),
                               rtol=ROUND)


def test_normal_force_broadcasts():
    fin = _alpha_iii(4)
    mach = np.array([[0.3], [2.0]])
    alpha = np.radians([[0.0, 5.0, 10.0]])
    for method in fins.FIN_METHODS:
        assert fins.fin_set_normal_force(fin, mach, alpha, ALPHA_S, method=method).shape == (2, 3)


def test_aerorep_third_order_term():
    """Subsonic: linear. Supersonic: C_N / (C_N_alpha alpha) = 1 + (K3/K1) alpha^2 below the
    detachment angle, held beyond it."""
    fin = RECT
    s = fin.planform_area
    for a in (0.05, 0.2, 0.35):
        ratio = fins.fin_set_normal_force(fin, 0.5, a, s) / (
            fins.fin_set_normal_force_slope(fin, 0.5, s) * a)
        assert float(ratio) == pytest.approx(1.0, rel=ROUND)
    m = 3.0
    k1, _, k3 = fins.busemann_coefficients(m)
    slope = float(fins.fin_set_normal_force_slope(fin, m, s))
    for a in (0.05, 0.2, 0.35):  # all below theta_max(3) = 34.1 deg
        cn = float(fins.fin_set_normal_force(fin, m, a, s))
        assert cn / (slope * a) == pytest.approx(1 + float(k3 / k1) * a * a, rel=ROUND)
    m = 1.5  # theta_max = 12.1 deg
    cap = float(fins.shock_detachment_angle(m))
    slope = float(fins.fin_set_normal_force_slope(fin, m, s))
    ratio = [float(fins.fin_set_normal_force(fin, m, a, s)) / (slope * a) for a in (cap, 0.3)]
    assert ratio[1] == pytest.approx(ratio[0], rel=ROUND)


def test_no_third_order_term_behind_a_subsonic_leading_edge():
    """Busemann's expansion needs a supersonic leading edge: a 75 deg delta stays linear in
    alpha until M cos(Lambda_LE) = 1 (M 3.86), then the term grows smoothly with Mach."""
    fin = _fin(root=0.2, tip=0.0, span=0.2 / math.tan(math.radians(75.0)), sweep=0.2)
    s = fin.planform_area
    edge = 1.0 / math.cos(fin.leading_edge_sweep_angle)
    assert edge == pytest.approx(1.0 / math.cos(math.radians(75.0)))
    a = 0.4
    for m in (1.2, 2.01, 3.0, edge):
        ratio = fins.fin_set_normal_force(fin, m, a, s) / (fins.fin_set_normal_force_slope(
            fin, m, s) * a)
        assert float(ratio) == pytest.approx(1.0, rel=ROUND)
    ratios = [float(fins.fin_set_normal_force(fin, m, a, s) / (
        fins.fin_set_normal_force_slope(fin, m, s) * a)) for m in (edge + 1e-3, 4.3, 5.0)]
    assert 1.0 < ratios[0] < 1.0 + 1e-5 and ratios[0] < ratios[1]
    # full from 1.2 / cos(Lambda_LE), although the delta's linear theory starts at M 1.2
    assert fins.supersonic_start_mach(fin) == pytest.approx(1.2, rel=ROUND)
    full = 1.2 / math.cos(fin.leading_edge_sweep_angle)
    for m in (full, 5.0):
        held = min(a, float(fins.shock_detachment_angle(m)))
        expected = 1.0 + float(fins._third_order_ratio(np.array(m))) * held * held
        ratio = fins.fin_set_normal_force(fin, m, a, s) / (fins.fin_set_normal_force_slope(
            fin, m, s) * a)
        assert float(ratio) == pytest.approx(expected, rel=1e-12)


def test_openrocket_stall_cap():
    """OpenRocket caps alpha at 20 deg: C_N is constant beyond."""
    fin = _alpha_iii(4)
    cn = fins.fin_set_normal_force(fin, 0.3, np.radians([20.0, 25.0, 40.0]), ALPHA_S,
                                   method="openrocket")
    np.testing.assert_allclose(cn, cn[0], rtol=ROUND)


# -- centre of pressure ------------------------------------------------------------------------
def test_subsonic_center_of_pressure_is_quarter_mac():
    for fin in (RECT, TAPERED, DELTA):
        x = fins.fin_center_of_pressure(fin, np.array([0.0, 0.5, 0.8]))
        np.testing.assert_allclose(x, fin.mac_leading_edge + 0.25 * fin.mac_length, rtol=ROUND)


def test_supersonic_center_of_pressure_moves_aft_to_the_centroid():
    """Linear theory: the tip loss vanishes as beta grows, so x_cp -> the panel centroid
    (1/(2 beta A)-small: rel 1e-3 at M 1000 for these panels)."""
    for fin in (RECT, TAPERED, _alpha_iii(3)):
        x = fins.fin_center_of_pressure(fin, np.array([0.3, 2.0, 6.0, 1000.0]))
        assert x[0] < x[1] < x[2] < x[3]
        assert x[3] == pytest.approx(fin.planform_centroid_x, rel=1e-3)


# -- inputs ------------------------------------------------------------------------------------
def test_bad_inputs():
    fin = RECT
    with pytest.raises(InputError):
        fins.panel_normal_force_slope(fin, 0.5, 0.01, method="barrowman")
    with pytest.raises(InputError):
        fins.panel_normal_force_slope(fin, -0.1, 0.01)
    with pytest.raises(InputError):
        fins.panel_normal_force_slope(fin, np.nan, 0.01)
    with pytest.raises(InputError):
        fins.panel_normal_force_slope(fin, 0.5, 0.0)
    with pytest.raises(InputError):
        fins.fin_center_of_pressure("fin", 0.5)
    with pytest.raises(InputError):
        fins.fin_set_normal_force(fin, 0.5, np.inf, 0.01)


# -- property: scaling -------------------------------------------------------------------------
@settings(max_examples=60, deadline=None)
@given(root=st.floats(0.02, 0.5), taper=st.floats(0.0, 1.0), span=st.floats(0.02, 0.5),
       sweep=st.floats(-0.3, 1.5), radius=st.floats(0.01, 0.3), le=st.floats(0.0, 3.0),
       k=st.floats(0.05, 20.0), mach=st.floats(0.0, 6.0), count=st.integers(1, 8),
       method=st.sampled_from(fins.FIN_METHODS))
def test_scaling_all_lengths(root, taper, span, sweep, radius, le, k, mach, count, method):
    """Lengths x k, reference area x k^2: C_N_alpha unchanged (rel 1e-9: the transonic bridge
    end slope is a finite difference in Mach, which does not scale) and x_cp x k."""
    fin = _fin(count=count, root=root, tip=taper * root, span=span, sweep=sweep * root, le=le,
               radius=radius)
    big = _fin(count=count, root=k * root, tip=k * taper * root, span=k * span,
               sweep=k * sweep * root, le=k * le, radius=k * radius)
    s = PI * radius**2
    cna = fins.fin_set_normal_force_slope(fin, mach, s, method=method)
    assert float(fins.fin_set_normal_force_slope(big, mach, k * k * s, method=method)) == (
        pytest.approx(float(cna), rel=1e-9))
    try:
        x = float(fins.fin_center_of_pressure(fin, mach, method=method))
    except OutOfRangeError:  # OpenRocket's classic cp pole for low aspect ratios
        return
    assert float(fins.fin_center_of_pressure(big, mach, method=method)) == pytest.approx(
        k * x, rel=1e-9)
