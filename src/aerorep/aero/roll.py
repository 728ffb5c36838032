"""Roll forcing by fin cant, roll damping, and the steady roll rate of linear rolling.

Section 14.3.3 of the chapter: canted fins spin the vehicle, and at small
angle of attack the steady roll rate is proportional to the cant and
independent of alpha ("linear rolling"). The rolling-moment coefficient is
written, like (14.1-9b),

    C_l = C_l_delta delta + C_l_p p d / (2V),

on q_bar S d, with positive cant delta defined as the sense that gives a
positive rolling moment and p positive in that same sense; C_l_p < 0 damps.

Strip theory (Barrowman [1]_; OpenRocket [2]_, "Roll dynamics"). Cut each of the
N panels into streamwise strips of chord c(xi) at the distance xi from the
axis, r <= xi <= r + s (r the body radius at the fins, s the exposed span).
A strip meets the incidence delta - p xi / V: the cant, less the helix
angle of the roll. Its normal force, a0 q_bar c(xi) dxi (delta - p xi/V),
has the arm xi, so one panel gives the rolling moment

    L' = a0 q_bar [delta integral c xi dxi - (p/V) integral c xi^2 dxi],

with integral c xi dxi = A (r + y_mac) (A the panel area, y_mac the MAC's
spanwise position from the root: the centroid of the planform) and

    I2 = integral_r^{r+s} c(xi) xi^2 dxi
       = (s/12) [(c_r + 3 c_t) s^2 + 4 (c_r + 2 c_t) s r + 6 (c_r + c_t) r^2]

for a trapezoidal panel (sweep does not change c(xi)). The section slope a0
is taken from the panel's own normal-force slope, a0 = CN_alpha_1 S / A,
in :func:`roll_forcing_cant` and :func:`roll_damping`, so that both carry
the same three-dimensional (aspect-ratio) and interference effects and the
steady roll rate is the strip-theory equilibrium p = delta V (r + y_mac) A / I2
at every Mach number. :func:`roll_damping_barrowman_strip` keeps the
two-dimensional section slope of Barrowman and OpenRocket instead.

References
----------
.. [1] J. S. Barrowman, "The practical calculation of the aerodynamic
   characteristics of slender finned vehicles", M.Sc. thesis, Catholic
   University of America, 1967 (roll forcing, eq. (3-31), and roll damping
   by strip theory).
.. [2] S. Niskanen, "OpenRocket technical documentation", 2013, chapter 3,
   section "Roll dynamics" (forcing, damping, equilibrium roll frequency); OpenRocket
   ``FinSetCalc`` (transonic interpolation of the damping from Mach 0.9 to 1.5).
.. [3] RocketPy, "Roll equations for high-powered rockets" (docs/technical/
   aerodynamics/roll_equations.rst, 2022) and RocketPy-Team/RocketPy pull
   request #122: the damping with the three-dimensional fin slope.
.. [4] J. W. Cornelisse, H. F. R. Schoyer, K. F. Wakker, "Rocket Propulsion and
   Spaceflight Dynamics", Pitman, 1979, ch. 14: (14.2-7), section 14.3.3.
.. [5] G. J. Adams and D. W. Dugan, "Theoretical damping in roll and rolling
   moments due to differential wing incidence for slender cruciform wings and
   wing-body combinations", NACA Report 1088, 1952 (and G. J. Adams, NACA
   TN 2270, 1951, whose summary gives the wing-alone figures checked in the
   tests: a slender cruciform damps roll 62 % more than a plane slender wing
   of the same span, and rolls 53 % less per unit of differential incidence
   of its horizontal panels).
.. [6] J. R. Spreiter, "The aerodynamic forces on slender plane- and
   cruciform-wing and body combinations", NACA Report 962, 1950 (the
   cruciform wing-body mapping z^2 + r^4 / z^2, generalised below to N panels).

Slender-body interference in roll
---------------------------------
The strip integrals treat the N panels as independent. At low aspect ratio
and near Mach 1 they are not: every panel's trailing vorticity meets its
neighbours, the body keeps the flow from crossing the axis, and the rolling
load is antisymmetric rather than the symmetric load of the panel's lift
slope. :func:`roll_interference_slender_body` gives slender-body theory's
ratio of the fin set's rolling moment (by cant, and by roll rate) to that
of N independent panels, and :func:`roll_interference_factor` carries it
over Mach: slender up to M 1; in supersonic flow only on the strips that can
feel the body and its neighbours, those inside the Mach cone of the root leading
edge (:func:`roll_junction_cone_fraction`).
"""

from __future__ import annotations

import math
import numbers
from functools import cache, lru_cache

import numpy as np

from aerorep.checks import finite_array as _array
from aerorep.checks import positive_number as _positive
from aerorep.errors import InputError
from aerorep.vehicle.geometry import FinSet

#: Mach number up to which the subsonic (Prandtl-Glauert) section slope is used, and from
#: which the supersonic (Ackeret) one is: OpenRocket FinSetCalc's CNA_SUBSONIC = 0.9 and
#: CNA_SUPERSONIC = 1.5, between which it interpolates the roll damping linearly in Mach.
STRIP_SUBSONIC_LIMIT = 0.9
STRIP_SUPERSONIC_LIMIT = 1.5


def _strip_second_moment(fin: FinSet) -> float:
    """I2 = integral_r^{r+s} c(xi) xi^2 dxi of one trapezoidal panel [m^4] (module notes)."""
    cr, ct, s, r = fin.root_chord, fin.tip_chord, fin.span, fin.body_radius
    return s / 12.0 * ((cr + 3.0 * ct) * s * s + 4.0 * (cr + 2.0 * ct) * s * r
                       + 6.0 * (cr + ct) * r * r)


# -- forcing -----------------------------------------------------------------------------------
def roll_forcing_cant(fin: FinSet, panel_cn_alpha, reference_length: float) -> np.ndarray:
    """Roll-forcing derivative C_l_delta of a canted fin set, Barrowman (1967).

    Each of the N panels, canted by delta, is a fin at incidence delta: its
    normal force CN_alpha_1 delta q_bar S acts at the planform centroid,
    at r + y_mac from the axis (the first term of the strip integral in the
    module notes). So (Barrowman [1]_ eq. (3-31), as quoted by RocketPy [3]_;
    OpenRocket [2]_, "Roll forcing coefficient")

        C_l_delta = N (r + y_mac) CN_alpha_1 / d,

    positive: positive cant gives a positive rolling moment.

    Parameters
    ----------
    fin : FinSet
        The fin set; N = ``fin.count``, r = ``fin.body_radius``,
        y_mac = ``fin.mac_span_position``.
    panel_cn_alpha : array_like
        CN_alpha_1 [1/rad on S] of ONE panel, for incidence normal to the
        panel (e.g. over Mach). The build-up passes the isolated panel's
        (:func:`aerorep.aero.fins.panel_normal_force_slope`) and multiplies the
        result by F_delta of :func:`roll_interference_factor`, which carries
        the body, the neighbouring panels and the antisymmetric load of a
        rolling fin set; the body-incidence K_W(B) of pitch does not apply.
    reference_length : float
        d [m].

    Returns
    -------
    numpy.ndarray
        C_l_delta [per rad of cant], shaped like ``panel_cn_alpha``. Valid
        sub- and supersonically with the CN_alpha_1 of that Mach, at small
        cant and angle of attack (below fin stall).
    """
    d = _positive("reference_length", reference_length)
    cna = _array("panel_cn_alpha", panel_cn_alpha)
    return np.asarray(fin.count * (fin.body_radius + fin.mac_span_position) * cna / d)


# -- damping -----------------------------------------------------------------------------------
def roll_damping(fin: FinSet, panel_cn_alpha, reference_length: float) -> np.ndarray:
    """Roll-damping derivative C_l_p of a fin set, strip theory with the panel's own slope.

    The second term of the strip integral of the module notes, with the
    section slope a0 = CN_alpha_1 S / A: a roll rate p gives each strip the
    incidence -p xi / V, and N panels give
    C_l = -N CN_alpha_1 (p/V) I2 / (A d). Per rad of p d/(2V):

        C_l_p = -2 N CN_alpha_1 I2 / (A d^2),
        I2 = integral_r^{r+s} c(xi) xi^2 dxi

    (closed form in the module notes; the body-radius terms are those in r).
    This is Barrowman's strip integral [1]_ [2]_ with the panel's
    three-dimensional slope in place of the two-dimensional one, as argued in
    RocketPy [3]_ (whose printed form divides by S where the strip theory
    has the panel area A: the section slope of a panel of slope CN_alpha_1
    on S is CN_alpha_1 S / A).

    Parameters
    ----------
    fin : FinSet
        The fin set (trapezoidal panels).
    panel_cn_alpha : array_like
        CN_alpha_1 [1/rad on S] of one panel, as in :func:`roll_forcing_cant`,
        e.g. over Mach.
    reference_length : float
        d [m].

    Returns
    -------
    numpy.ndarray
        C_l_p [per rad of p d/(2V)], negative, shaped like ``panel_cn_alpha``.

    Notes
    -----
    Valid sub- and supersonically with the CN_alpha_1 of that Mach, and
    continuous in Mach wherever it is; small helix angles p (r + s)/V (below
    stall, about 15 deg). The loading across the span is taken as in strip
    theory, proportional to the chord; a real panel unloads towards its tip,
    more in roll than in pitch, so this slightly overestimates the damping of
    low-aspect-ratio panels, while the two-dimensional slope of
    :func:`roll_damping_barrowman_strip` overestimates it much more. The
    reference area cancels: the result does not need S.
    """
    d = _positive("reference_length", reference_length)
    cna = _array("panel_cn_alpha", panel_cn_alpha)
    return np.asarray(-2.0 * fin.count * cna * _strip_second_moment(fin)
                      / (fin.planform_area * d * d))


def roll_damping_barrowman_strip(fin: FinSet, mach, reference_area: float,
                                 reference_length: float) -> np.ndarray:
    """Roll-damping derivative C_l_p by Barrowman's strip theory with 2-D section slopes.

    The strip integral of the module notes with the two-dimensional thin-wing
    section slope a0(M) (Barrowman [1]_; OpenRocket [2]_, "Roll damping coefficient"):

        C_l_p = -2 N a0(M) I2 / (S d^2),

    * M <= 0.9: a0 = 2 pi / sqrt(1 - M^2), thin-airfoil theory with the
      Prandtl-Glauert factor (OpenRocket's C_N_alpha_0);
    * M >= 1.5: a0 = 4 / sqrt(M^2 - 1), the linearised (Ackeret) flat plate
      of the chapter's (14.2-7);
    * in between, a0 linear in M between those two values, as OpenRocket
      interpolates the damping (the two theories are singular at M = 1).

    Parameters
    ----------
    fin : FinSet
        The fin set (trapezoidal panels).
    mach : array_like
        Free-stream Mach number [-], >= 0.
    reference_area : float
        S [m^2].
    reference_length : float
        d [m].

    Returns
    -------
    numpy.ndarray
        C_l_p [per rad of p d/(2V)], negative, shaped like ``mach``;
        continuous in Mach.

    Notes
    -----
    Two-dimensional strips ignore the tip and root losses of a finite
    panel, so for rocket fins (aspect ratio 1 to 3) this gives two to three
    times the damping of :func:`roll_damping`; it is what OpenRocket's
    linear damping is, and it makes the steady roll rate depend on Mach
    (OpenRocket's "Equilibrium roll frequency"). OpenRocket's supersonic strip uses
    K1 = 2/beta, the pressure coefficient of one face; the normal force of a
    flat plate has both faces, 4/beta, as in (14.2-7), which is used here.
    Valid at small helix angles; the transonic part is an interpolation, not
    a theory.
    """
    s_ref = _positive("reference_area", reference_area)
    d = _positive("reference_length", reference_length)
    m = _array("mach", mach)
    if np.any(m < 0.0):
        raise InputError(f"mach must not be negative, got {mach!r}")
    m_sub, m_sup = STRIP_SUBSONIC_LIMIT, STRIP_SUPERSONIC_LIMIT
    a_sub = 2.0 * math.pi / math.sqrt(1.0 - m_sub**2)
    a_sup = 4.0 / math.sqrt(m_sup**2 - 1.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        subsonic = 2.0 * math.pi / np.sqrt(1.0 - np.minimum(m, m_sub) ** 2)
        supersonic = 4.0 / np.sqrt(np.maximum(m, m_sup) ** 2 - 1.0)
    bridge = a_sub + (a_sup - a_sub) * (m - m_sub) / (m_sup - m_sub)
    a0 = np.where(m <= m_sub, subsonic, np.where(m >= m_sup, supersonic, bridge))
    return np.asarray(-2.0 * fin.count * a0 * _strip_second_moment(fin) / (s_ref * d * d))


# -- slender-body interference -----------------------------------------------------------------
#: Above this tau = r/s the double integral of :func:`roll_interference_slender_body` loses
#: digits (the panels are 1e-3 of the semispan); the factors are taken linearly from their
#: value here to 1 at tau = 1, the limit of a small panel on a large body (its image in the
#: body is its mirror panel: it lifts as half of the isolated two-panel wing), within 2e-4.
_SLENDER_ROLL_TAU_MAX = 0.999
#: Gauss-Legendre points per direction of the double integral, on a grid graded towards both
#: ends (hub and tip): 48 agree with 192 to 1e-9 for N = 1 to 8 and tau = 0 to 0.995 (4e-7
#: for 16 panels without body).
_SLENDER_ROLL_POINTS = 48


@cache
def _graded_nodes(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Nodes s in (0, 1) and weights of Gauss-Legendre through s = v^2 (3 - 2 v), which
    clusters them at both ends (the integrands' logarithmic end singularities)."""
    x, w = np.polynomial.legendre.leggauss(n)
    v = 0.5 * (x + 1.0)
    return v * v * (3.0 - 2.0 * v), 3.0 * v * (1.0 - v) * w


def _log_moment(x, tau: float) -> np.ndarray:
    """integral_tau^1 xi' ln|x - xi'| dxi' [closed form], for each x in [tau, 1]."""
    def primitive(y):  # of (y + x) ln|y|, y = xi' - x
        with np.errstate(divide="ignore", invalid="ignore"):
            log = np.where(y == 0.0, 0.0, np.log(np.abs(y)))
        return 0.5 * y * y * log - 0.25 * y * y + x * (y * log - y)
    return primitive(1.0 - x) - primitive(tau - x)


@lru_cache(maxsize=256)
def _slender_roll_factors(count: int, tau: float) -> tuple[float, float]:
    n_fins, b = count, 1.0 - tau
    a = 1.0 + tau**n_fins                                   # half-length of the mapped slit
    s, w = _graded_nodes(_SLENDER_ROLL_POINTS)
    xi, weight = tau + b * s, b * w
    t = (xi ** (0.5 * n_fins) + tau**n_fins * xi ** (-0.5 * n_fins)) / a   # cos theta
    c = np.sqrt(np.maximum(1.0 - t * t, 0.0))                             # sin theta
    # sin(theta_i -+ theta_j) from cos and sin: no cancellation where theta -> pi/2
    sin_minus = c[:, None] * t[None, :] - t[:, None] * c[None, :]
    sin_plus = c[:, None] * t[None, :] + t[:, None] * c[None, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = sin_minus / (xi[:, None] - xi[None, :])
    d_t = 0.5 * n_fins * (xi ** (0.5 * n_fins - 1.0) - tau**n_fins * xi ** (-0.5 * n_fins - 1.0))
    ratio[np.diag_indices_from(ratio)] = d_t / (a * np.maximum(c, 1e-300))  # -d theta/d xi
    tiny = np.finfo(float).tiny
    # ln|sin(th + th') / sin(th - th')| = ln|sin(th + th')| - ln|ratio| - ln|xi - xi'|:
    # the last term is integrated over xi' in closed form, the rest is smooth
    smooth = np.log(np.maximum(np.abs(sin_plus), tiny)) - np.log(np.maximum(np.abs(ratio), tiny))

    def moment(u):  # L / (rho V) for the normal velocity u(xi) of the plates
        return 2.0 * n_fins / math.pi * float(
            (weight * u) @ smooth @ (weight * xi) - np.sum(weight * u * _log_moment(xi, tau)))

    cant, rate = moment(np.ones_like(xi)), moment(xi)
    independent_cant = 2.0 * n_fins * (tau * math.pi * b * b / 4.0 + b**3 / 3.0)
    independent_rate = 2.0 * n_fins * (tau * tau * math.pi * b * b / 4.0
                                       + 2.0 * tau * b**3 / 3.0 + math.pi * b**4 / 16.0)
    return cant / independent_cant, rate / independent_rate


def roll_interference_slender_body(count: int, tau: float) -> tuple[float, float]:
    """(F_delta, F_p): slender-body rolling moments of N panels on a body over N independent panels.

    Slender-body theory (Adams & Dugan, NACA Report 1088 [5]_, for the
    cruciform): the rolling moment of the fins is rho V times the moment
    integral of the potential jump across the panels at the station of
    largest span, L = rho V N integral_r^s xi [phi] dxi. The cross-flow is
    the exterior of a circle of radius r with N equally spaced radial plates
    out to s, each plate moving normal to itself with u(xi) = V delta (cant)
    or p xi (roll rate), the circle at rest. The map Z = z^(N/2) takes two
    neighbouring sectors onto the Z-plane (roll symmetry: phi(-Z) = phi(Z)),
    and sigma = Z + r^N / Z (Spreiter's cruciform map [6]_ for N = 4) takes
    circle and plates onto one slit |sigma| < a = s^(N/2) + r^N s^(-N/2),
    the plates to its outer parts. There the potential jump of a slit with
    normal velocity v(t) on both faces is [phi] = sum_n A_n sin(n theta),
    t = a cos theta; the normal velocity is odd in sigma, so only even n
    appear, and in the plate coordinate xi the mapping's scale factors cancel:

        A_n = (8 / (n pi)) integral_r^s u(xi) sin(n theta(xi)) dxi,
        cos theta(xi) = (xi^(N/2) + r^N xi^(-N/2)) / a,
        L = (8 / pi) rho V N sum_{n even} (1/n) P_n[u] P_n[xi],  P_n[f] = integral f sin(n theta) dxi.

    The series converges slowly (as K^(-6/N) for a wing without body), so it
    is summed in closed form, sum_k sin(2k th) sin(2k th') / (2k) =
    (1/4) ln|sin(th + th') / sin(th - th')|:

        L = (2 N / pi) rho V integral integral u(xi) xi' ln|sin(th + th') / sin(th - th')| dxi dxi',

    the logarithm of |xi - xi'| integrated over xi' in closed form and the
    rest by Gauss-Legendre quadrature on a grid graded to both ends.

    The reference is N independent panels, each lifting as half of the
    isolated two-panel wing of span 2 (s - r) (the wing of the panel's lift
    slope, :func:`aerorep.aero.fins.panel_normal_force_slope`) with its
    slender elliptic loading, at the arm r + y from the axis:
    N rho V integral_0^b 2 u(r + y) sqrt(b^2 - y^2)(r + y) dy, b = s - r.
    The same slender-body reasoning gives the lift of such a panel, so the
    ratio carries what independent strips miss: the antisymmetric loading of
    a rolling wing, the neighbours' interference and the body.

    Parameters
    ----------
    count : int
        N, the number of panels equally spaced round the body, >= 1.
    tau : float
        r / s, the body radius over the semispan from the axis, 0 <= tau <= 1.

    Returns
    -------
    tuple of float
        F_delta (roll forcing by cant) and F_p (roll damping), each in (0, 1];
        1/2 for a plane wing without body (N = 2, tau = 0: its antisymmetric
        load), 4/pi^2 in damping for the cruciform wing (N = 4, tau = 0), both
        -> 1 as tau -> 1 (a small panel on a large body lifts with its mirror
        image). 48 x 48 quadrature points agree with 192 x 192 to 1e-9 for
        N = 1 to 8 (4e-7 for 16 panels without body); above tau = 0.999 the
        factors are linear to 1 at tau = 1.

    Notes
    -----
    Valid where slender-body theory is: panels of low aspect ratio, or near
    Mach 1 (small beta A); small cant and roll helix angles. It has no
    chordwise information, so the factor is applied to the strip integrals
    of :func:`roll_forcing_cant` and :func:`roll_damping`, which keep the
    planform's chordwise and spanwise weighting and the Mach number's panel
    slope.
    """
    if isinstance(count, bool) or not isinstance(count, numbers.Integral) or count < 1:
        raise InputError(f"count must be a whole number >= 1, got {count!r}")
    if isinstance(tau, bool) or not isinstance(tau, numbers.Real) \
            or not (math.isfinite(tau) and 0.0 <= tau <= 1.0):
        raise InputError(f"tau = r/s must be a number from 0 to 1, got {tau!r}")
    tau = float(tau)
    if tau <= _SLENDER_ROLL_TAU_MAX:
        return _slender_roll_factors(int(count), tau)
    top = _slender_roll_factors(int(count), _SLENDER_ROLL_TAU_MAX)
    weight = (tau - _SLENDER_ROLL_TAU_MAX) / (1.0 - _SLENDER_ROLL_TAU_MAX)
    return tuple(f + (1.0 - f) * weight for f in top)


def _moment_of_linear_chord(chord: float, slope, start, end, radius: float) -> np.ndarray:
    """integral_start^end (chord - slope y) (radius + y) dy, in closed form (z = radius + y)."""
    a = chord + slope * radius
    z0, z1 = radius + start, radius + end
    return a * (z1**2 - z0**2) / 2.0 - slope * (z1**3 - z0**3) / 3.0


def roll_junction_cone_fraction(fin: FinSet, mach) -> np.ndarray:
    """Share of a panel's strip roll forcing inside the region that can feel the junction.

    In linear supersonic flow a point of a panel can feel the body and the
    other panels only if it lies downstream of the Mach cone of the first point
    where the fin set's disturbance meets the body. With x from the root
    leading edge and y the span from the root, beta = sqrt(M^2 - 1), that
    region is x >= x_0 + beta y, with x_0 = 0 (the root leading edge) for a
    swept-back or unswept leading edge, and x_0 = (tan Lambda_LE + beta) s < 0
    for a forward-swept one while the tip leading edge's Mach line meets the
    body ahead of the root (beta < -tan Lambda_LE); NACA Report 1307's planar
    model uses the same Mach lines the other way round, for the root region's
    pressure carried onto the body (its eq. (22)). Outside the region a panel's
    linear-theory load is the isolated panel's. The strip forcing of the module
    notes weights a strip of chord c by xi = r + y, so the share is

        phi = integral l_in xi dy / integral c xi dy,

    l_in(y) = max(0, x_te(y) - max(x_le(y), x_0 + beta y)) the chord inside;
    l_in is piecewise linear in y for a trapezoid, so phi is in closed form. It is
    a share of strip weight (the strips spread the panel's mean slope evenly),
    not of the panel's own load distribution.

    Parameters
    ----------
    fin : FinSet
        Trapezoidal panels (root chord, tip chord, span, leading-edge offset ``sweep``,
        body radius).
    mach : array_like
        Mach number [-], >= 0.

    Returns
    -------
    numpy.ndarray
        phi [-], shaped like ``mach``: 1 for M <= 1 and while the cone holds the whole
        panel (beta <= tan Lambda_LE), then falling towards 0 as beta grows;
        continuous in Mach, with kinks where the Mach line crosses a panel corner.
        The panel is taken on a cylinder of the fin's body radius: a root over a
        boattail or a flare (whose junction starts elsewhere) is not modelled.
    """
    if not isinstance(fin, FinSet):
        raise InputError(f"fin must be a FinSet, got {type(fin).__name__}")
    m = _array("mach", mach)
    if np.any(m < 0.0):
        raise InputError(f"mach must not be negative, got {mach!r}")
    cr, ct, s, r = fin.root_chord, fin.tip_chord, fin.span, fin.body_radius
    t_le = fin.sweep / s
    taper = (cr - ct) / s  # the chord is c_r - taper y, the trailing edge x = c_r + t_te y
    t_te = t_le - taper
    whole = _moment_of_linear_chord(cr, taper, 0.0, s, r)
    beta = np.sqrt(np.maximum(m * m - 1.0, 0.0))
    x0 = np.minimum(0.0, (t_le + beta) * s)
    # the region's edge x_0 + beta y lies ahead of the leading edge (whole chord inside)
    # up to y_1, behind it beyond; ahead everywhere when the cone holds the whole panel
    ahead = beta <= t_le
    gap = np.where(ahead, 1.0, beta - t_le)
    y1 = np.where(ahead, s, np.clip(-x0 / gap, 0.0, s))
    # behind y_1 the chord inside is c_r - x_0 - (beta - t_te) y, down to 0 at y_2
    slope = beta - t_te
    y2 = np.where(slope > 0.0, np.clip((cr - x0) / np.where(slope > 0.0, slope, 1.0), y1, s), s)
    inside = (_moment_of_linear_chord(cr, taper, 0.0, y1, r)
              + _moment_of_linear_chord(cr - x0, slope, y1, y2, r))
    return np.where(m <= 1.0, 1.0, np.minimum(inside / whole, 1.0))


def roll_interference_factor(fin: FinSet, mach) -> tuple[np.ndarray, np.ndarray]:
    """(F_delta, F_p) over Mach: the fin set's rolling moments over N independent panels.

    * M <= 1: slender-body theory, :func:`roll_interference_slender_body`
      with tau = r / (r + s_e), as NACA Report 1307 keeps its slender-body
      interference through the transonic range. It is the small beta A limit:
      towards large aspect ratios the antisymmetric-load part of the factor
      tends to 1 (lifting-line strips), so for panels of A = 2 s_e^2 / A_panel
      above about 3 it over-reduces C_l_delta and C_l_p alike (their ratio,
      the steady roll rate, stays within 2 % of the strips' for four fins);
    * from the first Mach number of aerorep's linear supersonic fin theory,
      :func:`aerorep.aero.fins.supersonic_start_mach`: the slender-body reduction
      on the part of the strips that can feel the body and the other panels and
      none on the rest,

          F = 1 - (1 - F_slender) phi,

      phi the share of :func:`roll_junction_cone_fraction` (linear theory's domain
      of dependence). Taking the slender-body ratio inside that region is aerorep's
      approximation: no supersonic theory of a cruciform's interference in roll is
      implemented. In one limit it is exact: two panels without a body, canted
      (an incidence step at the root), whose conical linear-theory loading
      (2/pi) arcsin(beta y / x) inside the cone is, weighted by y, half the strip
      loading there, as the slender plane wing's F_delta = 1/2 says (unit tests);
    * between Mach 1 and that Mach number (transonic: disturbances still reach
      upstream) phi falls from 1 to its value there with a smoothstep in Mach.

    The damping takes the forcing's share phi (weighting xi) too, so that F_delta /
    F_p, the steady roll rate's factor, stays slender-body theory's at every Mach.
    Roll damping is not measured here, and the in-cone slender ratio has no support
    for it: a rolling plane wing without a body has an incidence continuous across
    the root, and linear theory gives it the strips' damping (F_p = 1) where this gives
    1 - phi / 2. Highly swept panels keep phi = 1 (and F_slender) up to
    beta = tan Lambda_LE (M 2 at 60 deg, 2.9 at 70 deg): not validated there.
    Against the Arcas Robin cant runs (TN D-4013/4014, validation cases
    arcas-robin-*-cant) the measured C_l over the independent strips is 0.49-0.50,
    0.67, 0.81-0.84, 0.87-0.89 and 0.92 at Mach 1.2, 1.5, 1.8, 2.3 and 2.96, and
    this F_delta 0.62, 0.69, 0.76, 0.84 and 0.89; the form was chosen with those
    readings in view, but nothing in it is fitted.

    Parameters
    ----------
    fin : FinSet
    mach : array_like
        Mach number, 0 to 6 [-].

    Returns
    -------
    tuple of numpy.ndarray
        F_delta and F_p [-], shaped like ``mach``, for :func:`roll_forcing_cant`
        and :func:`roll_damping`; continuous in Mach.
    """
    from aerorep.aero import fins as fin_aero

    if not isinstance(fin, FinSet):
        raise InputError(f"fin must be a FinSet, got {type(fin).__name__}")
    m = _array("mach", mach)
    if np.any(m < 0.0):
        raise InputError(f"mach must not be negative, got {mach!r}")
    f_cant, f_rate = roll_interference_slender_body(fin.count, fin.body_radius / fin.semispan)
    start = fin_aero.supersonic_start_mach(fin)
    phi_start = float(roll_junction_cone_fraction(fin, start))
    x = np.clip((m - 1.0) / (start - 1.0), 0.0, 1.0)
    bridge = 1.0 + (phi_start - 1.0) * x * x * (3.0 - 2.0 * x)
    phi = np.where(m >= start, roll_junction_cone_fraction(fin, np.maximum(m, start)), bridge)
    return (np.asarray(1.0 - (1.0 - f_cant) * phi), np.asarray(1.0 - (1.0 - f_rate) * phi))


# -- linear rolling ----------------------------------------------------------------------------
def steady_roll_rate(c_l_delta, cant, c_l_p, speed, reference_length: float) -> np.ndarray:
    """Steady roll rate of linear rolling, section 14.3.3 of the chapter.

    With the rolling moment C_l = C_l_delta delta + C_l_p p d/(2V) of the
    module notes, the roll settles where C_l = 0:

        p = -(C_l_delta delta / C_l_p) (2 V / d),

    proportional to the cant and to the speed and independent of alpha, the
    chapter's linear rolling. With :func:`roll_forcing_cant` and
    :func:`roll_damping` from the same panel slope it reduces to the
    strip-theory equilibrium p = delta V (r + y_mac) A / I2 (module notes),
    times F_delta / F_p of :func:`roll_interference_factor` where the
    build-up applies it (within 2 % of 1 for four fins at r/s 0.2 to 0.7).

    Parameters
    ----------
    c_l_delta : array_like
        C_l_delta [per rad of cant].
    cant : array_like
        Fin cant delta [rad].
    c_l_p : array_like
        C_l_p [per rad of p d/(2V)], < 0.
    speed : array_like
        Air speed V [m/s].
    reference_length : float
        d [m].

    Returns
    -------
    numpy.ndarray
        Roll rate p [rad/s], the broadcast of the inputs. Valid at small
        alpha (no roll lock-in or speed-up, which the chapter treats
        qualitatively) and steady flight: the time to reach it,
        I_xx / (-C_l_p q_bar S d^2 / (2V)), must be short against the changes
        of V.
    """
    d = _positive("reference_length", reference_length)
    clp = _array("c_l_p", c_l_p)
    if np.any(clp >= 0.0):
        raise InputError(f"c_l_p must be negative (roll damping), got {c_l_p!r}")
    return np.asarray(-_array("c_l_delta", c_l_delta) * _array("cant", cant) / clp
                      * 2.0 * _array("speed", speed) / d)
