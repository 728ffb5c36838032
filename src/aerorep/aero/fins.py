"""Normal force and centre of pressure of trapezoidal fin sets, isolated from the body.

"Isolated" means the exposed panels alone: two opposite panels joined at their
roots form the wing of NACA Report 1307 (span 2s, area 2 A_panel, aspect
ratio A = 2 s^2 / A_panel, :attr:`~aerorep.vehicle.geometry.FinSet.aspect_ratio`).
The body's effect on the fins and the fins' carry-over onto the body are in
:mod:`aerorep.aero.interference`. Coefficients are on the caller's reference
area, angles in radians, positions in metres from the nose tip.

Two method sets (:data:`FIN_METHODS`):

``"aerorep"``
    * subsonic, M <= 0.8: the Helmbold-Diederich lifting-surface formula with
      the Prandtl-Glauert (Goethert) compressibility rule, USAF DATCOM
      4.1.3.2 [4]_ (Barrowman's "Diederich" formula [1]_ [3]_ at M = 0);
      centre of pressure at the quarter chord of the MAC (Barrowman [1]_ [2]_);
    * supersonic, from :func:`supersonic_start_mach`: linear (Ackeret) strip
      theory, (14.2-7), less the lift lost in the Mach cone of each panel tip,
      integrated from the conical tip solution of a rectangular wing [6]_,
      in forward or (reverse-flow theorem [13]_) reversed flow, whichever
      has the unswept edge at the tip; exactly (14.2-8) for a rectangular panel; the centre of pressure is the
      load centroid of the same distribution (NACA 1307 eq. (63) for a
      rectangular panel [5]_); the Busemann third-order term adds
      (K3 / K1) alpha^2 to C_N / alpha [1]_ [9]_, held beyond the shock
      detachment angle, where the leading edge is supersonic
      (M cos(Lambda_LE) > 1; none behind a subsonic one);
    * a delta with an unswept trailing edge (to 0.1 % of the root chord,
      :func:`_is_plain_delta`) has linear theory for a subsonic leading edge
      too (Stewart's conical solution [7]_), so its supersonic theory starts
      at M 1.2 and its load centroid is 2/3 of the root chord; any other fin
      with a subsonic leading edge is bridged, so results change in kind at
      that 0.1 % (an 80 deg delta at M 1.2: 18 % in fin lift);
    * transonic: a cubic Hermite bridge in Mach between the two, so value and
      first derivative are continuous at every Mach number, except linear
      theory's own kink in a delta's lift at its sonic leading edge.

``"openrocket"``
    OpenRocket's classic fin model [8]_ [9]_, reproduced to match its
    numbers: Barrowman's subsonic formula up to M 0.9, Barrowman's
    third-order strip formula from M 1.5 with OpenRocket's tabulated K1, K2,
    K3, a quartic in Mach between, the centre of pressure polynomial between
    M 0.5 and 2 and the empirical formula above, and the MIL-HDBK-762 fin-fin
    factors.

References
----------
.. [1] J. S. Barrowman, "The practical calculation of the aerodynamic
   characteristics of slender finned vehicles", M.Sc. thesis, Catholic
   University of America, 1967.
.. [2] J. S. Barrowman and J. A. Barrowman, "The theoretical prediction of
   the center of pressure", NARAM-8, 1966.
.. [3] F. W. Diederich, "A plan-form parameter for correlating certain
   aerodynamic characteristics of swept wings", NACA TN 2335, 1951.
.. [4] R. D. Finck, "USAF Stability and Control DATCOM", AFWAL-TR-83-3048,
   1978, section 4.1.3.2, eq. 4.1.3.2-a (with kappa = 1, thin-airfoil section).
.. [5] W. C. Pitts, J. N. Nielsen and G. E. Kaattari, "Lift and center of
   pressure of wing-body-tail combinations at subsonic, transonic, and
   supersonic speeds", NACA Report 1307, 1957.
.. [6] E. A. Bonney, "Aerodynamic characteristics of rectangular wings at
   supersonic speeds", J. Aeronaut. Sci. 14 (1947) 110-116; the same tip-cone
   solution in H. Ashley and M. Landahl, "Aerodynamics of Wings and Bodies",
   Addison-Wesley, 1965, ch. 7.
.. [7] A. E. Puckett and H. J. Stewart, "Aerodynamic performance of delta
   wings at supersonic speeds", J. Aeronaut. Sci. 14 (1947) 567-578 (a delta
   with supersonic edges has C_L_alpha = 4/beta; with subsonic edges
   2 pi tan(epsilon) / E(k), from H. J. Stewart, "The lift of a delta wing at
   supersonic speeds", Q. Appl. Math. 4 (1946) 246-254).
.. [8] OpenRocket, ``core/.../aerodynamics/barrowman/FinSetCalc.java``
   (openrocket/openrocket, the version of commit 8fa969d8, 2025-11-02, before
   the NACA-1307 interference of pull requests #3220 and #3263 and the cp
   clamp of #3262).
.. [9] S. Niskanen, "OpenRocket technical documentation", 2013, chapter
   "Aerodynamic properties of model rockets", section "Planar fins" (single
   fin C_N_alpha sub- and supersonic, multiple fins, centre of pressure).
.. [10] MIL-HDBK-762(MI), "Design of aerodynamically stabilized free
   rockets", US Army Missile Command, 1990, p. 5-24 (via [9]_).
.. [11] J. D. Anderson, "Fundamentals of Aerodynamics", 6th ed.,
   McGraw-Hill, 2017, sec. 1.10.2 (transonic regime 0.8 < M < 1.2).
.. [12] R. T. Jones, "Wing plan forms for high-speed flight", NACA Report
   863, 1947 (simple sweep theory: the Mach number normal to an edge
   governs the flow about it).
.. [13] C. E. Brown, "The reversibility theorem for thin airfoils in subsonic
   and supersonic flow", NACA Report 986, 1950 (a flat wing has the same lift
   in forward and reversed flow at the same Mach number).
.. [14] J. C. Evvard, "Use of source distributions for evaluating theoretical
   aerodynamics of thin finite wings at supersonic speeds", NACA Report 951,
   1950 (the diaphragm of a subsonic side edge cancels the wing area between
   the tip and the Mach line reflected from it).
"""

from __future__ import annotations

import math
import numbers

import numpy as np
from scipy.special import ellipe

from aerorep.constants import GAMMA_AIR
from aerorep.errors import InputError, OutOfRangeError
from aerorep.vehicle.geometry import FinSet

FIN_METHODS = ("aerorep", "openrocket")

#: Lower and upper Mach numbers of the transonic regime, 0.8 < M < 1.2 (Anderson [11]_).
#: aerorep's subsonic formula is used up to the lower one; its supersonic linear theory
#: from the upper one applied to the Mach number normal to the fin edges [12]_.
TRANSONIC_MACH = (0.8, 1.2)

#: Gauss-Legendre order of the tip-cone quadratures (spectral after the end
#: substitution; 40 nodes reproduce (14.2-8) to round-off).
_GAUSS_ORDER = 40
_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(_GAUSS_ORDER)
_GAUSS_X, _GAUSS_W = 0.5 * (_GAUSS_X + 1.0), 0.5 * _GAUSS_W  # on [0, 1]

#: Relative Mach step of the one-sided numerical derivatives at the bridge end.
_DERIVATIVE_STEP = 1e-5

# -- OpenRocket's constants, FinSetCalc.java [8]_ ---------------------------------------------
#: Mach numbers bounding OpenRocket's transonic fin interpolation (CNA_SUBSONIC, CNA_SUPERSONIC).
OPENROCKET_FIN_MACH = (0.9, 1.5)
#: OpenRocket tabulates K1, K2, K3 from M 1.5 in steps of 0.1 up to (not including) M 5,
#: interpolates linearly and holds the end values outside.
_OR_TABLE_STEP, _OR_TABLE_END = 0.1, 5.0
#: OpenRocket's stall angle: fin C_N is computed with alpha capped at 20 deg (STALL_ANGLE).
OPENROCKET_STALL_ANGLE = math.radians(20.0)
#: Mach numbers between which OpenRocket's fin cp moves from 0.25 MAC to the empirical formula.
OPENROCKET_CP_MACH = (0.5, 2.0)
#: Constant of the supersonic fin-cp formula (A beta - 0.67) / (2 A beta - 1): NACA 1307
#: eq. (63) [5]_ for a rectangular wing, where it is 2/3 (Fleeman's and OpenRocket's 0.67).
_OR_CP_CONSTANT = 0.67

#: Normal force of six and eight fins relative to four fins of the same panel, MIL-HDBK-762
#: p. 5-24 [10]_ (via Niskanen [9]_, who interpolates 5 and 7 fins linearly between them).
_MIL_HDBK_RATIO_TO_FOUR_FINS = {4: 1.0, 6: 1.37, 8: 1.62}
#: Fin-fin factor assumed by OpenRocket beyond eight fins, for lack of data [9]_.
_MANY_FIN_FACTOR_ABOVE_EIGHT = 0.75


# -- validation --------------------------------------------------------------------------------
def _check_fin(fin) -> FinSet:
    if not isinstance(fin, FinSet):
        raise InputError(f"fin must be a FinSet, got {type(fin).__name__}")
    return fin


def _check_method(method: str) -> str:
    if method not in FIN_METHODS:
        raise InputError(f"unknown fin method {method!r}; known: {', '.join(FIN_METHODS)}")
    return method


def _check_area(reference_area) -> float:
    if isinstance(reference_area, bool) or not isinstance(reference_area, numbers.Real):
        raise InputError(f"reference_area must be a number, got {reference_area!r}")
    area = float(reference_area)
    if not (math.isfinite(area) and area > 0.0):
        raise InputError(f"reference_area must be positive and finite, got {area!r} m^2")
    return area


def _check_mach(mach) -> np.ndarray:
    m = np.asarray(mach, dtype=float)
    if not np.all(np.isfinite(m)) or np.any(m < 0.0):
        raise InputError("mach must be finite and >= 0", expected="Mach numbers 0 to 6")
    return m


# -- small numerical helpers -------------------------------------------------------------------
def _hermite(x, x0: float, x1, y0, y1, d0, d1):
    """Cubic Hermite interpolant on [x0, x1] with end values y and end slopes d."""
    h = x1 - x0
    t = (x - x0) / h
    t2, t3 = t * t, t * t * t
    return ((2 * t3 - 3 * t2 + 1) * y0 + (t3 - 2 * t2 + t) * h * d0
            + (-2 * t3 + 3 * t2) * y1 + (t3 - t2) * h * d1)


def _forward_derivative(f, x):
    """Second-order one-sided derivative (-3 f(x) + 4 f(x+h) - f(x+2h)) / 2h."""
    h = _DERIVATIVE_STEP * np.maximum(x, 1.0)
    return (-3.0 * f(x) + 4.0 * f(x + h) - f(x + 2.0 * h)) / (2.0 * h)


def _smoothstep(t):
    t = np.clip(t, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


# -- Busemann / third-order strip coefficients -------------------------------------------------
def busemann_coefficients(mach, gamma: float = GAMMA_AIR):
    """Strip pressure coefficients C_p = K1 eta + K2 eta^2 + K3 eta^3 at surface inclination eta.

    K1 = 2 / beta (Ackeret), K2 = ((gamma + 1) M^4 - 4 beta^2) / (4 beta^4)
    (Busemann's second-order term), K3 = ((gamma + 1) M^8 + (2 gamma^2 - 7 gamma - 5) M^6
    + 10 (gamma + 1) M^4 + 8) / (6 beta^7) (third order), beta = sqrt(M^2 - 1), as
    used by Barrowman [1]_ and printed by Niskanen [9]_ ("Planar fins").

    Parameters
    ----------
    mach : array_like
        Mach number M > 1 [-].
    gamma : float, optional
        Ratio of specific heats [-], default that of air.

    Returns
    -------
    tuple of numpy.ndarray
        (K1, K2, K3) [-], shaped like ``mach``.

    Notes
    -----
    For a flat plate at incidence alpha the lower surface sees eta = +alpha and
    the upper eta = -alpha, so the normal force per unit area is
    Delta C_p = 2 K1 alpha + 2 K3 alpha^3: the second-order term cancels (it
    acts only with thickness, on the pitching moment). The expansion holds
    while the shock stays attached and M alpha is small (hypersonic similarity
    parameter below about 1): against exact oblique-shock/Prandtl-Meyer values
    of a flat plate it is within 0.3 % at M 2, alpha 10 deg, but 20 % high at
    M 6, alpha 20 deg.
    """
    m = np.asarray(mach, dtype=float)
    if np.any(m <= 1.0):
        raise OutOfRangeError("busemann_coefficients needs M > 1")
    b2 = m * m - 1.0
    beta = np.sqrt(b2)
    k1 = 2.0 / beta
    k2 = ((gamma + 1.0) * m**4 - 4.0 * b2) / (4.0 * b2 * b2)
    k3 = ((gamma + 1.0) * m**8 + (2.0 * gamma**2 - 7.0 * gamma - 5.0) * m**6
          + 10.0 * (gamma + 1.0) * m**4 + 8.0) / (6.0 * beta**7)
    return k1, k2, k3


def shock_detachment_angle(mach, gamma: float = GAMMA_AIR) -> np.ndarray:
    """Largest flow deflection with an attached oblique shock, theta_max(M) [rad].

    theta from the theta-beta-M relation
    tan(theta) = 2 cot(beta) (M^2 sin^2 beta - 1) / (M^2 (gamma + cos 2 beta) + 2)
    at the shock angle of maximum deflection,
    sin^2 beta = [(gamma + 1) M^2 / 4 - 1 + sqrt((gamma + 1)((gamma + 1) M^4 / 16
    + (gamma - 1) M^2 / 2 + 1))] / (gamma M^2)
    (Ames Research Staff, NACA Report 1135, 1953, eqs. 138 and 168).
    0 at M = 1, 23.0 deg at M 2, 42.4 deg at M 6 (air).

    Parameters
    ----------
    mach : array_like
        Mach number >= 1 [-].
    gamma : float, optional
        Ratio of specific heats [-].
    """
    m = np.asarray(mach, dtype=float)
    if np.any(m < 1.0):
        raise OutOfRangeError("shock_detachment_angle needs M >= 1")
    m2 = m * m
    sin2 = ((gamma + 1.0) * m2 / 4.0 - 1.0 + np.sqrt(
        (gamma + 1.0) * ((gamma + 1.0) * m2 * m2 / 16.0 + (gamma - 1.0) * m2 / 2.0 + 1.0))) / (
        gamma * m2)
    b = np.arcsin(np.sqrt(np.clip(sin2, 0.0, 1.0)))
    return np.arctan(2.0 / np.tan(b) * (m2 * np.sin(b) ** 2 - 1.0)
                     / (m2 * (gamma + np.cos(2.0 * b)) + 2.0))


# -- aerorep: subsonic -------------------------------------------------------------------------
def panel_lift_slope_helmbold_diederich(fin: FinSet, mach) -> np.ndarray:
    """Lift-curve slope of the two-panel wing on its area, Helmbold-Diederich, compressible.

    USAF DATCOM eq. 4.1.3.2-a [4]_ with kappa = 1 (thin-airfoil section slope
    2 pi / beta):

        C_L_alpha = 2 pi A / (2 + sqrt(4 + A^2 (beta^2 + tan^2 Lambda_c/2)))

    with A = 2 s^2 / A_panel, beta^2 = 1 - M^2 and Lambda_c/2 the mid-chord sweep.
    It is Diederich's formula [3]_ applied, by the Prandtl-Glauert (Goethert)
    rule, to the equivalent incompressible wing (aspect ratio beta A, sweep
    atan(tan Lambda / beta)); at M = 0 it equals Barrowman's form [1]_
    2 pi A / (2 + sqrt(4 + (beta A / cos Lambda_c/2)^2)).

    Parameters
    ----------
    fin : FinSet
    mach : array_like
        Mach number [-], valid 0 to 0.8 (subcritical); evaluated up to 1.

    Returns
    -------
    numpy.ndarray
        C_L_alpha [1/rad] on the area of the panels (per panel: on A_panel).
    """
    m = np.minimum(_check_mach(mach), 1.0)
    a = fin.aspect_ratio
    tan2 = math.tan(fin.midchord_sweep_angle) ** 2
    root = np.sqrt(4.0 + a * a * (1.0 - m * m + tan2))
    return 2.0 * math.pi * a / (2.0 + root)


def _helmbold_diederich_mach_derivative(fin: FinSet, mach) -> np.ndarray:
    """d C_L_alpha / dM of :func:`panel_lift_slope_helmbold_diederich`, analytic."""
    m = np.minimum(np.asarray(mach, dtype=float), 1.0)
    a = fin.aspect_ratio
    tan2 = math.tan(fin.midchord_sweep_angle) ** 2
    root = np.sqrt(4.0 + a * a * (1.0 - m * m + tan2))
    return 2.0 * math.pi * a**3 * m / (root * (2.0 + root) ** 2)


# -- aerorep: supersonic -----------------------------------------------------------------------
def supersonic_start_mach(fin: FinSet) -> float:
    """Lowest Mach number of aerorep's supersonic linear theory for ``fin`` [-].

    The largest of

    * 1.2 / cos(Lambda) for the leading and the trailing edge: the transonic
      regime ends at M 1.2 [11]_, applied to the Mach number normal to each
      edge (simple sweep theory [12]_); this also makes both edges supersonic,
      which strip theory needs;
    * sqrt(1 + (c_t / 2s)^2): the Mach cone from one panel's tip leading edge
      must not reach the opposite panel's tip chord (beta A >= 1 for a
      rectangular fin), where the tip-loss superposition stops being exact.

    A delta with an unswept trailing edge (:func:`_is_plain_delta`) has an exact
    linear theory for a subsonic leading edge as well
    (:func:`panel_lift_slope_delta_stewart`), so only its trailing edge counts:
    it starts at M 1.2.
    """
    fin = _check_fin(fin)
    if _is_plain_delta(fin):
        return TRANSONIC_MACH[1]
    cos_edge = min(math.cos(fin.leading_edge_sweep_angle), math.cos(fin.trailing_edge_sweep_angle))
    normal = TRANSONIC_MACH[1] / cos_edge
    cone = math.sqrt(1.0 + (fin.tip_chord / (2.0 * fin.span)) ** 2)
    return max(normal, cone)


#: A panel is a delta for :func:`panel_lift_slope_delta_stewart` when its tip chord and the
#: offset of its tip trailing edge from the root's are both within this fraction of the
#: root chord: a design tolerance, so that a delta given by its sweep angle (75 deg is
#: 2e-4 c_r off in floating point after unit conversion) or with a token tip chord is one.
_DELTA_TOLERANCE = 1e-3


def _is_plain_delta(fin: FinSet) -> bool:
    """True for a delta panel (tip chord ~0) whose trailing edge is unswept (tip above the root TE)."""
    tol = _DELTA_TOLERANCE * fin.root_chord
    return fin.tip_chord <= tol and abs(fin.sweep + fin.tip_chord - fin.root_chord) <= tol


def panel_lift_slope_delta_stewart(fin: FinSet, mach) -> np.ndarray:
    """Supersonic lift-curve slope of a delta wing on its area, linear theory [-/rad].

    The two panels joined at their roots form a delta of semi-apex angle
    epsilon, tan(epsilon) = s / x_tip = cot(Lambda_LE). With m = beta tan(epsilon):

    * m < 1, subsonic leading edge (Stewart's conical solution, as in Puckett
      & Stewart [7]_): C_L_alpha = 2 pi tan(epsilon) / E(k), k = sqrt(1 - m^2),
      E the complete elliptic integral of the second kind;
    * m >= 1, supersonic leading edge: 4 / beta, Ackeret's two-dimensional
      value (14.2-7), exact for a delta [7]_.

    Continuous at the sonic leading edge (E(0) = pi/2), where linear theory has
    a kink, and 2 pi tan(epsilon) = pi A / 2 as beta -> 0 (slender-wing theory).
    Valid for a flat delta with an unswept trailing edge, from M 1.2
    (:func:`supersonic_start_mach`); the loading is conical, so the centre of
    pressure is the centroid, 2/3 of the root chord, at every Mach number.
    A subsonic leading edge's suction and vortex lift are not in it.

    Parameters
    ----------
    fin : FinSet
        A delta panel with an unswept trailing edge (:func:`_is_plain_delta`).
    mach : array_like
        Mach number > 1 [-].

    Returns
    -------
    numpy.ndarray
        C_L_alpha [1/rad] on the panels' own area.
    """
    if not _is_plain_delta(fin):
        raise InputError("panel_lift_slope_delta_stewart needs a delta panel (tip chord 0) "
                         "with an unswept trailing edge")
    m = _check_mach(mach)
    if np.any(m <= 1.0):
        raise OutOfRangeError("delta-wing linear theory needs M > 1")
    beta = np.sqrt(m * m - 1.0)
    tan_eps = fin.span / fin.sweep
    k_prime = beta * tan_eps
    sub = k_prime < 1.0
    parameter = np.where(sub, 1.0 - k_prime * k_prime, 0.0)  # scipy's ellipe takes k^2
    subsonic_edge = 2.0 * math.pi * tan_eps / ellipe(parameter)
    return np.where(sub, subsonic_edge, 4.0 / beta)


def _supersonic_lift(fin: FinSet):
    """The linear theory aerorep uses from :func:`supersonic_start_mach`."""
    if _is_plain_delta(fin):
        return lambda x: panel_lift_slope_delta_stewart(fin, x)
    return lambda x: panel_lift_slope_ackeret_tip_cone(fin, x)


def _supersonic_center_of_pressure(fin: FinSet):
    if _is_plain_delta(fin):
        return lambda x: np.full_like(np.asarray(x, dtype=float), fin.planform_centroid_x)
    return lambda x: panel_center_of_pressure_ackeret_tip_cone(fin, x)


def _tip_cone_strips(x_len, b):
    """Lift deficit and its moment about the tip leading edge, per unit width, of one strip.

    In the Mach cone of a streamwise tip the loading is (4 alpha / beta)
    (2/pi) asin(sqrt(b / x')) of the two-dimensional value, b = beta d at
    inboard distance d from the tip, x' behind the tip leading edge [6]_. The
    deficit 1 - (2/pi) asin(sqrt(b/x')) integrates in closed form from x' = b to
    the trailing edge x' = X:
    D = X - (2/pi)(X asin(sqrt(b/X)) + sqrt(b (X - b))),
    M = X^2/2 - (2/pi)(X^2/2 asin(sqrt(b/X)) + sqrt(b)/4 ((2/3)(X - b)^1.5 + 2 b (X - b)^0.5)).
    """
    x_len = np.maximum(x_len, 0.0)
    inside = x_len > b
    xs = np.where(inside, x_len, 1.0)
    bs = np.where(inside, b, 0.0)
    asin = np.arcsin(np.sqrt(np.clip(bs / xs, 0.0, 1.0)))
    rest = np.maximum(xs - bs, 0.0)
    deficit = xs - (2.0 / math.pi) * (xs * asin + np.sqrt(bs * rest))
    moment = 0.5 * xs * xs - (2.0 / math.pi) * (
        0.5 * xs * xs * asin + 0.25 * np.sqrt(bs) * ((2.0 / 3.0) * rest**1.5
                                                      + 2.0 * bs * np.sqrt(rest)))
    return np.where(inside, deficit, 0.0), np.where(inside, moment, 0.0)


def _tip_cone_loss(fin: FinSet, beta, *, reverse: bool = False):
    """Lift deficit area [m^2] and its moment about the tip LE [m^3] of one panel tip cone.

    ``reverse=True`` gives the deficit of the same wing in reversed flow (only the
    area is meaningful then): its leading edge is the trailing edge, and its
    trailing edge at distance d from the tip lies c_t + d tan(Lambda_LE) behind
    the tip, that is t_TE = -tan(Lambda_LE) below.

    The cone spreads inboard from the tip leading edge along the Mach line
    x' = beta d; where it crosses the root it continues onto the mirror panel
    of the two-panel wing (the root is not an edge). The trailing edge bounds
    it: X(d) = c_t - t_TE d on the panel and c_t + t_TE (d - 2s) on the mirror
    panel. The end of each piece where the Mach line meets the trailing edge
    and the square-root start at the tip are removed by the substitutions
    d = d_1 sin^2(pi w / 2) on the panel and d = d_2 - (d_2 - s) w^2 on the mirror
    panel (the integrand grows like sqrt(d) from the tip and vanishes like
    (d_b - d)^1.5 at the trailing edge), so Gauss-Legendre converges spectrally.
    """
    beta = np.asarray(beta, dtype=float)[..., None]
    s, ct = fin.span, fin.tip_chord
    t_te = -fin.sweep / s if reverse else (fin.sweep + ct - fin.root_chord) / s
    if ct <= 0.0:
        zero = np.zeros(beta.shape[:-1])
        return zero, zero
    d1 = ct / (beta + t_te)  # Mach line meets the panel's trailing edge
    crosses = d1 > s
    end_a = np.where(crosses, s, d1)
    w = _GAUSS_X
    # d = end sin^2(pi w / 2): smooth at the tip (integrand ~ sqrt(d)) and at d1 (~ (d1 - d)^1.5)
    d = end_a * np.sin(0.5 * math.pi * w) ** 2
    jac = 0.5 * math.pi * end_a * np.sin(math.pi * w) * _GAUSS_W
    da, ma = _tip_cone_strips(ct - t_te * d, beta * d)
    deficit = np.sum(da * jac, axis=-1)
    moment = np.sum(ma * jac, axis=-1)
    # mirror panel: from the root (d = s) to where the Mach line meets its trailing edge
    d2 = np.where(crosses, (ct - 2.0 * s * t_te) / np.where(crosses, beta - t_te, 1.0), s)
    d2 = np.minimum(d2, 2.0 * s)
    span_b = np.maximum(d2 - s, 0.0)
    d = d2 - span_b * w * w
    jac = 2.0 * span_b * w * _GAUSS_W
    db, mb = _tip_cone_strips(ct + t_te * (d - 2.0 * s), beta * d)
    deficit = deficit + np.sum(db * jac, axis=-1)
    moment = moment + np.sum(mb * jac, axis=-1)
    return deficit, moment


def _supersonic_beta(fin: FinSet, mach) -> np.ndarray:
    """beta = sqrt(M^2 - 1), checking that both edges are supersonic (M cos(Lambda) > 1)."""
    m = _check_mach(mach)
    cos_edge = min(math.cos(fin.leading_edge_sweep_angle), math.cos(fin.trailing_edge_sweep_angle))
    if np.any(m * cos_edge <= 1.0):
        raise OutOfRangeError("supersonic strip theory needs supersonic fin edges, "
                              f"M cos(Lambda) > 1, i.e. M > {1.0 / cos_edge:.4g} for this fin")
    return np.sqrt(m * m - 1.0)


def _reverse_flow_weight(fin: FinSet) -> float:
    """Weight of the reversed-flow tip loss: |tan Lambda_LE| / (|tan Lambda_LE| + |tan Lambda_TE|).

    1 for an unswept trailing edge and 0 for an unswept leading edge, the two
    cases where the rectangular tip-cone solution is exact in one of the two
    flow directions (see :func:`panel_lift_slope_ackeret_tip_cone`); a
    rectangle (both 0, both directions exact and equal) gets 1/2.
    """
    t_le = abs(math.tan(fin.leading_edge_sweep_angle))
    t_te = abs(math.tan(fin.trailing_edge_sweep_angle))
    return 0.5 if t_le + t_te == 0.0 else t_le / (t_le + t_te)


def panel_lift_slope_ackeret_tip_cone(fin: FinSet, mach) -> np.ndarray:
    """Supersonic lift-curve slope of the two-panel wing on its area, linear theory, tip losses.

    C_L_alpha = (4 / beta) (1 - D / A_panel), beta = sqrt(M^2 - 1):
    Ackeret's two-dimensional value (14.2-7) on every streamwise strip, less
    the lift D lost in the Mach cone of the panel tip, integrated from the
    conical tip solution of a rectangular wing [6]_ (see :func:`_tip_cone_loss`).

    That solution is exact where the edge at the cone's apex is unswept. In
    forward flow the apex is the tip's leading edge; by the reverse-flow
    theorem [13]_ the lift is also that of the wing flown backwards, whose cone
    starts at the tip's trailing edge. So D is exact for an unswept leading edge
    (forward flow) and for an unswept trailing edge (reversed flow, the
    clipped delta of most rocket fins); between them D is the mean of the two
    weighted by :func:`_reverse_flow_weight` (D is continuous in the
    planform). Checked against Evvard's source-distribution solution of the
    forward flow [14]_ (numerical quadrature, ``tests/unit/test_aero_fins.py``):
    exact for both unswept cases, and 3.5 % low for a 30 deg parallelogram at
    M 1.6, where forward flow alone was 6.4 % high and reversed flow alone
    13 % low. For the Arcas Robin fin (30 deg leading edge, unswept trailing
    edge) the forward-flow form used until December 2026 was 14.5 % high at
    M 1.5 and 1.4 % at M 3. A fin whose tip trailing edge lies ahead of the
    root's (forward-swept trailing edge) comes out high in both directions,
    and so does the mean: +6.0 % at M 1.70 and +3.6 % at M 2 for the
    ``hpr_k650`` example's fin (45 deg leading edge, -11 deg trailing edge),
    +7.5 % at M 1.28 for a 15 deg / -20 deg fin; ``sounding_rocket_m4``'s
    (55 deg, 8 deg) is 0.9 % low at M 2.3.

    For a rectangular panel D = c^2 / (4 beta) and this is exactly (14.2-8),
    C_L_alpha = (4/beta)(1 - 1/(2 beta A)), valid for beta A >= 1. A delta with
    supersonic edges has no tip and 4/beta [7]_.

    Parameters
    ----------
    fin : FinSet
    mach : array_like
        Mach number >= :func:`supersonic_start_mach` [-] (evaluated wherever
        both edges are supersonic; below the start the public functions
        bridge).

    Raises
    ------
    OutOfRangeError
        If an edge is subsonic, M cos(Lambda) <= 1.

    Returns
    -------
    numpy.ndarray
        C_L_alpha [1/rad] on the panels' own area.
    """
    beta = _supersonic_beta(fin, mach)
    weight = _reverse_flow_weight(fin)
    deficit = 0.0
    if weight > 0.0:
        deficit = weight * _tip_cone_loss(fin, beta, reverse=True)[0]
    if weight < 1.0:
        deficit = deficit + (1.0 - weight) * _tip_cone_loss(fin, beta)[0]
    return (4.0 / beta) * (1.0 - deficit / fin.planform_area)


def panel_center_of_pressure_ackeret_tip_cone(fin: FinSet, mach) -> np.ndarray:
    """Absolute x of the supersonic panel load [m], linear theory with tip losses.

    The load centroid of the distribution of
    :func:`panel_lift_slope_ackeret_tip_cone`: uniform 4 alpha / beta over the
    panel (centroid x_c) less the tip-cone deficit D with moment M_D about the
    tip leading edge x_tLE:
    x_cp = (A_panel x_c - x_tLE D - M_D) / (A_panel - D).
    For a rectangular panel this is NACA 1307 eq. (63) [5]_ with its exact
    constant, x_cp / c = (A beta - 2/3) / (2 A beta - 1); it moves aft towards
    the centroid (the MAC mid-point) as beta grows.

    This is the forward-flow distribution: the reverse-flow theorem that gives
    the lift of a swept leading edge exactly gives no moment. For a swept
    leading edge it is therefore approximate: on the Arcas Robin fin at M 1.5
    Evvard's solution [14]_ puts the panel load 0.032 root chords further
    forward (0.5065 against 0.5388 c_r behind the root leading edge).
    """
    beta = _supersonic_beta(fin, mach)
    deficit, moment = _tip_cone_loss(fin, beta)
    area = fin.planform_area
    return (area * fin.planform_centroid_x - fin.tip_leading_edge * deficit - moment) / (
        area - deficit)


def _third_order_ratio(mach) -> np.ndarray:
    """K3 / K1 of :func:`busemann_coefficients`: C_N / alpha = C_N_alpha (1 + (K3/K1) alpha^2)."""
    k1, _, k3 = busemann_coefficients(mach)
    return k3 / k1


# -- aerorep: all Mach numbers -----------------------------------------------------------------
def _aerorep_panel_lift_slope(fin: FinSet, m: np.ndarray) -> np.ndarray:
    """C_L_alpha on the panel area for all Mach numbers, C1 across the transonic bridge."""
    m_sub, m_sup = TRANSONIC_MACH[0], supersonic_start_mach(fin)
    out = np.empty_like(m)
    lo, hi = m <= m_sub, m >= m_sup
    mid = ~(lo | hi)
    if np.any(lo):
        out[lo] = panel_lift_slope_helmbold_diederich(fin, m[lo])
    sup = _supersonic_lift(fin)
    if np.any(hi):
        out[hi] = sup(m[hi])
    if np.any(mid):
        y0 = float(panel_lift_slope_helmbold_diederich(fin, m_sub))
        d0 = float(_helmbold_diederich_mach_derivative(fin, m_sub))
        y1 = float(sup(np.array(m_sup)))
        d1 = float(_forward_derivative(sup, np.array(m_sup)))
        out[mid] = _hermite(m[mid], m_sub, m_sup, y0, y1, d0, d1)
    return out


def _aerorep_nonlinear_terms(fin: FinSet, m: np.ndarray):
    """g(M) and alpha_max(M) of C_N = C_N_alpha alpha (1 + g min(alpha, alpha_max)^2).

    g = K3/K1 supersonically (0 subsonically) and alpha_max the shock
    detachment angle (:func:`shock_detachment_angle`): beyond it the
    third-order expansion has no attached-shock solution to approximate and
    the ratio is held. Busemann's expansion is that of a section with an
    attached shock at a supersonic leading edge, so g stays 0 while the Mach
    number normal to the leading edge is subsonic (M cos(Lambda_LE) < 1, simple
    sweep theory, as in :func:`supersonic_start_mach`): a highly swept fin has no
    such non-linearity far above Mach 1 (a 75 deg delta up to M 3.9; its
    leading-edge vortex lift, as a subsonic fin's, is not modelled). From
    max(M 0.8, 1 / cos(Lambda_LE)) g rises to its value at the later of the
    start of the supersonic theory and 1.2 / cos(Lambda_LE) (the two differ
    only for a delta, whose linear theory starts at M 1.2) with a smoothstep
    weight, and alpha_max is held at that Mach below it (value continuous in
    Mach; the expansion itself is singular at M = 1 and is not used there).
    """
    m_sub = max(TRANSONIC_MACH[0], 1.0 / math.cos(fin.leading_edge_sweep_angle))
    m_sup = max(supersonic_start_mach(fin),
                TRANSONIC_MACH[1] / math.cos(fin.leading_edge_sweep_angle))
    g = np.zeros_like(m)
    cap = np.full_like(m, float(shock_detachment_angle(m_sup)))
    hi = m >= m_sup
    if np.any(hi):
        g[hi] = _third_order_ratio(m[hi])
        cap[hi] = shock_detachment_angle(m[hi])
    mid = (m > m_sub) & ~hi
    if np.any(mid):
        g1 = float(_third_order_ratio(np.array(m_sup)))
        g[mid] = g1 * _smoothstep((m[mid] - m_sub) / (m_sup - m_sub))
    return g, cap


def _aerorep_center_of_pressure(fin: FinSet, m: np.ndarray) -> np.ndarray:
    m_sub, m_sup = TRANSONIC_MACH[0], supersonic_start_mach(fin)
    quarter = fin.mac_leading_edge + 0.25 * fin.mac_length
    out = np.full_like(m, quarter)
    hi = m >= m_sup
    sup = _supersonic_center_of_pressure(fin)
    if np.any(hi):
        out[hi] = sup(m[hi])
    mid = (m > m_sub) & ~hi
    if np.any(mid):
        y1 = float(sup(np.array(m_sup)))
        d1 = float(_forward_derivative(sup, np.array(m_sup)))
        out[mid] = _hermite(m[mid], m_sub, m_sup, quarter, y1, 0.0, d1)
    return out


# -- OpenRocket --------------------------------------------------------------------------------
_OR_TABLE_MACH = OPENROCKET_FIN_MACH[1] + _OR_TABLE_STEP * np.arange(
    int((_OR_TABLE_END - OPENROCKET_FIN_MACH[1]) / _OR_TABLE_STEP))
_OR_K1, _OR_K2, _OR_K3 = busemann_coefficients(_OR_TABLE_MACH)


def _polynomial_constraint_inverse(value_at, slope_at, second_at=(), third_at=()):
    """Inverse of the matrix mapping monomial coefficients to the given constraints."""
    rows = []
    n = len(value_at) + len(slope_at) + len(second_at) + len(third_at)
    k = np.arange(n, dtype=float)
    for order, points in enumerate((value_at, slope_at, second_at, third_at)):
        for x in points:
            falling = np.ones(n)
            for j in range(order):
                falling = falling * (k - j)
            power = np.where(k >= order, k - order, 0.0)
            rows.append(np.where(k >= order, falling * float(x) ** power, 0.0))
    return np.linalg.inv(np.array(rows))


#: OpenRocket's transonic fin polynomial: values at 0.9 and 1.5, slopes at 0.9 and 1.5,
#: zero second derivative at 0.9 (PolyInterpolator in FinSetCalc [8]_): a quartic.
_OR_TRANSONIC_INVERSE = _polynomial_constraint_inverse(
    OPENROCKET_FIN_MACH, OPENROCKET_FIN_MACH, (OPENROCKET_FIN_MACH[0],))
#: OpenRocket's cp polynomial: p(0.5) = 0.25, p'(0.5) = 0, p(2), p'(2) of the supersonic
#: formula, p''(2) = p'''(2) = 0 [9]_: a quintic (OpenRocket hard-codes its coefficients).
_OR_CP_INVERSE = _polynomial_constraint_inverse(
    OPENROCKET_CP_MACH, OPENROCKET_CP_MACH, (OPENROCKET_CP_MACH[1],), (OPENROCKET_CP_MACH[1],))


def _polyval(coefficients, x):
    """Evaluate sum_k c_k x^k, coefficients along the first axis."""
    out = np.zeros_like(x)
    for c in coefficients[::-1]:
        out = out * x + c
    return out


def panel_normal_force_openrocket(fin: FinSet, mach, alpha=0.0) -> np.ndarray:
    """OpenRocket's C_N / alpha of one isolated panel on the panel's own area [1/rad].

    As ``calculateFinCNa1`` of FinSetCalc [8]_ [9]_:

    * M <= 0.9: Barrowman's Diederich formula [1]_,
      2 pi (s^2/A) / (1 + sqrt(1 + (1 - M^2) (s^2 / (A cos Lambda_c/2))^2));
    * M >= 1.5: K1 + K2 alpha' + K3 alpha'^2 with K1..K3 of
      :func:`busemann_coefficients` tabulated every 0.1 from M 1.5 to 4.9,
      interpolated linearly and held beyond 4.9; alpha' = min(|alpha|, 20 deg).
      This is the pressure coefficient of one surface (OpenRocket's
      simplification of Barrowman's strip method), so its linear term 2/beta
      is half of (14.2-7);
    * between: the quartic through both values and slopes with zero curvature
      at 0.9. As in OpenRocket the subsonic slope uses the current Mach number
      and the supersonic slope only the K1 term.

    Parameters
    ----------
    fin : FinSet
    mach : array_like
        Mach number [-].
    alpha : array_like, optional
        Angle of attack [rad], broadcast with ``mach``; enters only above M 0.9.

    Returns
    -------
    numpy.ndarray
        C_N / alpha [1/rad] on A_panel, the broadcast shape of mach and alpha.
    """
    m, a = np.broadcast_arrays(_check_mach(mach), np.asarray(alpha, dtype=float))
    m, a = m.astype(float), np.minimum(np.abs(a), OPENROCKET_STALL_ANGLE)
    a = np.minimum(a, math.pi - a)
    s, area = fin.span, fin.planform_area
    k = s * s / (area * math.cos(fin.midchord_sweep_angle))
    lo_m, hi_m = OPENROCKET_FIN_MACH

    def subsonic(x):
        return 2.0 * math.pi * s * s / area / (1.0 + np.sqrt(1.0 + (1.0 - x * x) * k * k))

    def supersonic(x, aa):
        k1 = np.interp(x, _OR_TABLE_MACH, _OR_K1)
        k2 = np.interp(x, _OR_TABLE_MACH, _OR_K2)
        k3 = np.interp(x, _OR_TABLE_MACH, _OR_K3)
        return k1 + k2 * aa + k3 * aa * aa

    out = np.empty(m.shape)
    lo, hi = m <= lo_m, m >= hi_m
    mid = ~(lo | hi)
    out[lo] = subsonic(m[lo])
    out[hi] = supersonic(m[hi], a[hi])
    if np.any(mid):
        x, aa = m[mid], a[mid]
        sq = math.sqrt(1.0 + (1.0 - lo_m**2) * k * k)
        sub_v = 2.0 * math.pi * s * s / area / (1.0 + sq)
        sub_d = 2.0 * x * math.pi * s**6 / ((area * math.cos(fin.midchord_sweep_angle)) ** 2
                                            * area * sq * (1.0 + sq) ** 2)
        sup_v = supersonic(np.full_like(x, hi_m), aa)
        sup_d = -2.0 * hi_m / (hi_m**2 - 1.0) ** 1.5
        rhs = np.array(np.broadcast_arrays(sub_v, sup_v, sub_d, sup_d, 0.0))
        coefficients = _OR_TRANSONIC_INVERSE @ rhs
        out[mid] = _polyval(coefficients, x)
    return out


def center_of_pressure_fraction_openrocket(fin: FinSet, mach) -> np.ndarray:
    """OpenRocket's fin cp as a fraction of the MAC aft of its leading edge [-].

    0.25 up to M 0.5 (Barrowman); from M 2 the empirical (A beta - 0.67) /
    (2 A beta - 1) (Fleeman, "Tactical Missile Design", p. 33; NACA 1307
    eq. (63) [5]_, the rectangular-wing result, valid for A beta > 1); between,
    the quintic of [9]_ (value and slope at both ends, zero second and third
    derivative at M 2), solved here from those conditions.

    Raises
    ------
    OutOfRangeError
        Where the classic formula leaves the chord (A beta near 0.5, its pole;
        OpenRocket issue #3196, clamped by OpenRocket only since PR #3262).
    """
    m = _check_mach(mach)
    ar = fin.aspect_ratio
    lo_m, hi_m = OPENROCKET_CP_MACH

    def formula(x):
        beta = np.sqrt(np.maximum(x * x - 1.0, 0.0))
        with np.errstate(divide="ignore", invalid="ignore"):
            return (ar * beta - _OR_CP_CONSTANT) / (2.0 * ar * beta - 1.0)

    b2 = math.sqrt(hi_m**2 - 1.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        f2 = float(formula(np.array(hi_m)))
        df2 = (ar * (hi_m / b2) * (2.0 * _OR_CP_CONSTANT - 1.0)
               / (2.0 * ar * b2 - 1.0) ** 2)
    out = np.full(m.shape, 0.25)
    hi = m >= hi_m
    out[hi] = formula(m[hi])
    mid = (m > lo_m) & ~hi
    if np.any(mid):
        coefficients = _OR_CP_INVERSE @ np.array([0.25, f2, 0.0, df2, 0.0, 0.0])
        out[mid] = _polyval(coefficients, m[mid])
    if not np.all((out >= 0.0) & (out <= 1.0)):
        raise OutOfRangeError(
            f"OpenRocket's classic fin-cp formula is singular for this fin (aspect ratio "
            f"{ar:.3g}: A beta = 0.5 in or near the Mach range); use method='aerorep'")
    return out


# -- public API --------------------------------------------------------------------------------
def many_fin_factor(count: int) -> float:
    """Fin-fin interference factor of ``count`` equally spaced fins [-].

    The normal force of N fins is factor(N) (N/2) C_N_alpha,panel. Six and
    eight fins give 1.37 and 1.62 times four fins (MIL-HDBK-762 p. 5-24
    [10]_), so factor = 4 r_N / N; five and seven interpolate r linearly
    (Niskanen [9]_): 0.948, 0.9133, 0.8543, 0.81 for N = 5..8 (OpenRocket
    rounds to 0.948, 0.913, 0.854, 0.810). 1 for N <= 4. Beyond eight no data
    exist; 0.75 is OpenRocket's assumption.
    """
    if isinstance(count, bool) or not isinstance(count, numbers.Integral) or count < 1:
        raise InputError(f"count must be a whole number >= 1, got {count!r}")
    n = int(count)
    if n <= 4:
        return 1.0
    if n > 8:
        return _MANY_FIN_FACTOR_ABOVE_EIGHT
    table = _MIL_HDBK_RATIO_TO_FOUR_FINS
    if n in table:
        ratio = table[n]
    else:
        ratio = 0.5 * (table[n - 1] + table[n + 1])
    return 4.0 * ratio / n


def _projection_sum(count: int, roll: float) -> float:
    """Sum over panels of sin^2(roll + 2 pi k / N): N/2 exactly for N >= 3."""
    if count >= 3:
        return 0.5 * count
    return float(sum(math.sin(roll + 2.0 * math.pi * k / count) ** 2 for k in range(count)))


def panel_normal_force_slope(fin: FinSet, mach, reference_area: float, *,
                             method: str = "aerorep") -> np.ndarray:
    """C_N_alpha of ONE isolated exposed panel (no body) on ``reference_area``.

    The lift-curve slope of the two-panel wing per unit of its area, times
    A_panel / S. ``"aerorep"``: Helmbold-Diederich up to M 0.8
    (:func:`panel_lift_slope_helmbold_diederich`), linear theory with tip
    losses from :func:`supersonic_start_mach`
    (:func:`panel_lift_slope_ackeret_tip_cone`; a delta with an unswept
    trailing edge: :func:`panel_lift_slope_delta_stewart`), a cubic Hermite bridge
    between (value and first derivative continuous). ``"openrocket"``:
    :func:`panel_normal_force_openrocket` at alpha = 0.

    Parameters
    ----------
    fin : FinSet
    mach : array_like
        Mach number, 0 to 6 [-].
    reference_area : float
        S [m^2].
    method : {"aerorep", "openrocket"}

    Returns
    -------
    numpy.ndarray
        C_N_alpha [1/rad] on S, shaped like ``mach``.
    """
    fin, method, area = _check_fin(fin), _check_method(method), _check_area(reference_area)
    m = _check_mach(mach)
    if method == "openrocket":
        per_area = panel_normal_force_openrocket(fin, m)
    else:
        per_area = _aerorep_panel_lift_slope(fin, m.astype(float).ravel()).reshape(m.shape)
    return per_area * (fin.planform_area / area)


def fin_set_normal_force_slope(fin: FinSet, mach, reference_area: float, *,
                               method: str = "aerorep", roll: float = math.pi / 2) -> np.ndarray:
    """C_N_alpha of all panels of the set in the pitch plane, isolated (no body), on S.

    Panel k sits at roll angle phi_k = roll + 2 pi k / N from the pitch plane
    and meets the cross-flow at alpha sin(phi_k); its normal force resolved
    into the pitch plane is C_N_alpha,panel sin^2(phi_k) (Niskanen [9]_,
    "Multiple fin C_N_alpha"). For N >= 3 the sum is N/2 whatever the roll
    angle; times :func:`many_fin_factor` (N > 4).

    Parameters
    ----------
    fin, mach, reference_area, method
        As :func:`panel_normal_force_slope`.
    roll : float, optional
        Roll angle of panel 0 from the pitch plane [rad]; matters only for
        N = 1 and 2. Default pi/2: a single panel, or the two panels of a
        planar wing, broadside to the cross-flow (largest lift). OpenRocket's
        unit-test orientation of the Alpha III with 1 or 2 fins is roll = 0
        (edge-on, no fin lift).

    Returns
    -------
    numpy.ndarray
        C_N_alpha [1/rad] on S, shaped like ``mach``.
    """
    fin = _check_fin(fin)
    factor = _projection_sum(fin.count, float(roll)) * many_fin_factor(fin.count)
    return factor * panel_normal_force_slope(fin, mach, reference_area, method=method)


def fin_set_normal_force(fin: FinSet, mach, alpha, reference_area: float, *,
                         method: str = "aerorep", roll: float = math.pi / 2) -> np.ndarray:
    """C_N(alpha) of the isolated fin set on S, odd in alpha.

    ``"aerorep"``: C_N = C_N_alpha alpha (1 + g min(|alpha|, theta_max)^2),
    g = K3/K1 of the third-order strip theory (:func:`busemann_coefficients`)
    from :func:`supersonic_start_mach` (a delta's from 1.2 / cos(Lambda_LE)),
    0 subsonically and while the leading
    edge is subsonic (linear, no stall or vortex-lift model), faired between
    (continuous in Mach); theta_max the shock
    detachment angle (:func:`shock_detachment_angle`), beyond which the ratio
    is held. Against exact oblique-shock/Prandtl-Meyer strips of a flat
    plate the factor is within 2 % for M <= 3 wherever the shock is attached,
    8 % high at M 4, alpha 20 deg and 19 % high at M 6, alpha 20 deg
    (M alpha > 1, the hypersonic-similarity range).
    ``"openrocket"``: OpenRocket's C_N = C_N_alpha(alpha') min(|alpha|, 20 deg),
    its K2 and K3 terms included above M 0.9
    (:func:`panel_normal_force_openrocket`). Both equal
    :func:`fin_set_normal_force_slope` times alpha as alpha -> 0.

    Parameters
    ----------
    fin, mach, reference_area, method, roll
        As :func:`fin_set_normal_force_slope`.
    alpha : array_like
        Angle of attack [rad], broadcast with ``mach``; about 0 to 20 deg.

    Returns
    -------
    numpy.ndarray
        C_N [-] on S, the broadcast shape of mach and alpha.
    """
    fin, method, area = _check_fin(fin), _check_method(method), _check_area(reference_area)
    m = _check_mach(mach)
    a = np.asarray(alpha, dtype=float)
    if not np.all(np.isfinite(a)):
        raise InputError("alpha must be finite")
    factor = (_projection_sum(fin.count, float(roll)) * many_fin_factor(fin.count)
              * fin.planform_area / area)
    if method == "openrocket":
        per_area = panel_normal_force_openrocket(fin, m, a)
        _, a_b = np.broadcast_arrays(m, a)
        return factor * per_area * np.sign(a_b) * np.minimum(np.abs(a_b), OPENROCKET_STALL_ANGLE)
    flat = m.astype(float).ravel()
    slope = _aerorep_panel_lift_slope(fin, flat).reshape(m.shape)
    g, cap = (v.reshape(m.shape) for v in _aerorep_nonlinear_terms(fin, flat))
    held = np.minimum(np.abs(a), cap)
    return factor * slope * a * (1.0 + g * held * held)


def fin_center_of_pressure(fin: FinSet, mach, *, method: str = "aerorep") -> np.ndarray:
    """Absolute x of the fin-set normal force [m from the nose tip] versus Mach.

    ``"aerorep"``: the quarter chord of the MAC up to M 0.8 (Barrowman [1]_
    [2]_), the load centroid of the supersonic linear theory from
    :func:`supersonic_start_mach` (:func:`panel_center_of_pressure_ackeret_tip_cone`,
    NACA 1307 eq. (63) for a rectangular fin; a delta's conical load: the
    planform centroid), a cubic Hermite bridge
    between (continuous with its first derivative). ``"openrocket"``: MAC
    leading edge + :func:`center_of_pressure_fraction_openrocket` times the
    MAC. Independent of alpha and of the number of panels.

    Parameters
    ----------
    fin : FinSet
    mach : array_like
        Mach number, 0 to 6 [-].
    method : {"aerorep", "openrocket"}

    Returns
    -------
    numpy.ndarray
        x_cp [m], shaped like ``mach``.
    """
    fin, method = _check_fin(fin), _check_method(method)
    m = _check_mach(mach)
    if method == "openrocket":
        fraction = center_of_pressure_fraction_openrocket(fin, m)
        return fin.mac_leading_edge + fraction * fin.mac_length
    return _aerorep_center_of_pressure(fin, m.astype(float).ravel()).reshape(m.shape)
