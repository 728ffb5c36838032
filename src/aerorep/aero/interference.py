"""Fin-body interference: the body's effect on the fins and the fins' lift carried onto the body.

With the isolated fin set's normal force C_N,W (:mod:`aerorep.aero.fins`),
the fin set on the body carries K_W(B) C_N,W on its panels and induces
K_B(W) C_N,W on the body (Pitts, Nielsen and Kaattari, NACA Report 1307
[1]_; the chapter's interference paragraph in 14.2.1). tau = r / s with r the
body radius at the fins and s = r + exposed span the semispan from the axis
(:attr:`~aerorep.vehicle.geometry.FinSet.semispan`).

* K_W(B): slender-body theory, NACA 1307 eq. (14), at every Mach number, as
  the report recommends (linear theory misses the measured loss of panel lift
  near the body; the two differ by less than 5 % where linear theory applies).
* K_B(W): slender-body theory, eq. (21), up to M 1, whatever the afterbody:
  the report, USAF DATCOM [6]_ (Fig. 4.3.1.2-10 below, Figs. 4.3.1.2-11A/B
  only supersonically) and OpenRocket's NACA 1307 model [5]_ all keep the
  slender-body value at subsonic and transonic speeds, where the carry-over is
  fully developed at the station of largest span; no subsonic afterbody
  correction is published. Supersonically, once the report's condition eq.
  (22) holds and the flow is past the transonic range, its planar
  linear-theory model: the pressure field of each panel's root region carried
  onto a planar strip of width 2r standing for the body, eq. (23) for a
  supersonic leading edge (beta m > 1), (24) for a subsonic one, (25) at
  beta m = 1, over the region between the Mach lines of the root leading and
  trailing edges, clipped where the body of radius r ends (eq. (70)'s
  finite-afterbody form: behind the fins, or over a boattail or at a base
  ahead of the root trailing edge); a cubic Hermite bridge in Mach between
  (continuous with its first derivative).
* Barrowman's K_T(B) = 1 + r / (s_e + r) [2]_, the factor OpenRocket
  applies to the fin normal force [3]_.

In slender-body theory K_W(B) + K_B(W) = (1 + tau)^2 exactly: the lift of a
slender wing-body, 2 pi q alpha (s^2 - r^2 + r^4/s^2) (Spreiter, NACA Report
962), less the body's own 2 pi q alpha r^2, divided by the exposed wing's
2 pi q alpha (s - r)^2. :func:`fin_on_body_factor_slender` uses that identity.

References
----------
.. [1] W. C. Pitts, J. N. Nielsen and G. E. Kaattari, "Lift and center of
   pressure of wing-body-tail combinations at subsonic, transonic, and
   supersonic speeds", NACA Report 1307, 1957: eqs. (14), (21), (22)-(26),
   (66)-(70) and appendix D. The supersonic body-pressure integrals and
   their domain follow the report as restated in the OpenRocket technical
   documentation (2026 revision, "Fin-body interference") and OpenRocket's
   NACA1307FinBodyInterference.java [5]_; the eq. (23) kernel is re-derived
   here from the supersonic source solution, eq. (24) (subsonic leading edge)
   is taken from [5]_ and checked against eq. (23) at beta m = 1.
.. [2] J. S. Barrowman and J. A. Barrowman, "The theoretical prediction of
   the center of pressure", NARAM-8, 1966, p. 36 (a straight-line fit of the
   report's slender-body K_T(B), with K_B(T) neglected "to simplify the
   interference calculations"); J. S. Barrowman, M.Sc. thesis, 1967.
.. [3] OpenRocket FinSetCalc.java (commit 8fa969d8, 2025-11-02):
   ``cna *= 1 + tau`` with ``tau = r / (span + r)``, span the exposed span.
.. [4] J. R. Spreiter, "The aerodynamic forces on slender plane- and
   cruciform-wing and body combinations", NACA Report 962, 1950.
.. [5] OpenRocket, ``core/.../aerodynamics/barrowman/NACA1307FinBodyInterference.java``
   (pull request #3263, "Complete the NACA 1307 fin-body interference
   model", 2026): slender-body K_B(W) up to M 0.9 for every afterbody, the
   planar integrals (eqs. 23/25 and 66/69, and the beta m < 1 kernel) clipped
   at the end of the cylindrical body; it declines the model when the
   cylinder ends ahead of the root trailing edge.
.. [6] R. D. Finck, "USAF Stability and Control DATCOM", AFWAL-TR-83-3048,
   1978, section 4.3.1.2 (Figs. 4.3.1.2-10, -11A, -11B).
"""

from __future__ import annotations

import math
import numbers

import numpy as np

from aerorep.aero import fins as fin_aero
from aerorep.errors import InputError
from aerorep.vehicle.geometry import Body, FinSet

#: Below 1 - tau = 0.02 the closed form of eq. (14) loses digits to cancellation (numerator
#: and denominator ~ (1 - tau)^2: 3e-13 at the switch); its Taylor series about tau = 1,
#: to (1 - tau)^9 (truncation < 1e-18 there), is used instead.
_SERIES_BELOW = 0.02
#: pi times the Taylor coefficients of eq. (14) in e = 1 - tau, e^0 .. e^9 (derived with sympy).
_SERIES_PI_COEFFICIENTS = (2.0 * math.pi, 8.0 / 3.0 - 2.0 * math.pi, math.pi / 2.0 - 4.0 / 3.0,
                           2.0 / 15.0, 1.0 / 15.0, 1.0 / 35.0, 1.0 / 105.0, 1.0 / 630.0,
                           -1.0 / 1260.0, -13.0 / 13860.0)
#: NACA 1307 keeps slender-body K_B(W) through the transonic range; aerorep holds it up to M 1.
_SLENDER_UP_TO_MACH = 1.0
#: NACA 1307 eq. (22): the planar supersonic model applies when
#: beta A (1 + lambda)(1 + 1/(beta m)) > 4, i.e. s_e (beta + tan Lambda_LE) > c_r: the Mach
#: line from the tip leading edge reaches the root behind the root trailing edge.
_PLANAR_CRITERION = 4.0
#: Relative tolerance on radii when finding where the body of the fins' radius ends.
_RADIUS_RTOL = 1e-6

_GAUSS_ORDER = 32
_GX, _GW = np.polynomial.legendre.leggauss(_GAUSS_ORDER)
_GX, _GW = 0.5 * (_GX + 1.0), 0.5 * _GW  # on [0, 1]


def _tau(tau) -> np.ndarray:
    t = np.asarray(tau, dtype=float)
    if not np.all(np.isfinite(t)) or np.any((t < 0.0) | (t > 1.0)):
        raise InputError("tau = r/s must be in [0, 1]")
    return t


def body_on_fin_factor_slender(tau) -> np.ndarray:
    """K_W(B): lift of the panels in the presence of the body over the isolated panels' lift.

    NACA Report 1307 eq. (14) [1]_ (slender-body theory):

        K_W(B) = (2 / pi) {(1 + tau^4) [atan((1/tau - tau)/2)/2 + pi/4]
                 - tau^2 [(1/tau - tau) + 2 atan(tau)]} / (1 - tau)^2

    It equals (4 / (pi (1 - tau)^2)) int_tau^1 sqrt((1 + tau^2)^2 - (u + tau^2/u)^2) du,
    the spanwise loading of the circle-plus-plate cross-flow (checked in the tests).
    Rises monotonically from 1 at tau = 0 to 2 at tau = 1; near tau = 1 its series
    2 - 2(3 pi - 4)/(3 pi) e + (3 pi - 8)/(6 pi) e^2 + 2/(15 pi) e^3 + e^4/(15 pi) + ...,
    e = 1 - tau, is used (to e^9).

    Parameters
    ----------
    tau : array_like
        r / s in [0, 1] [-].

    Returns
    -------
    numpy.ndarray
        K_W(B) [-], shaped like ``tau``. Valid at every Mach number in the
        report's recommendation (small alpha, zero fin incidence).
    """
    t = _tau(tau)
    e = 1.0 - t
    pi = math.pi
    with np.errstate(divide="ignore", invalid="ignore"):
        ts = np.where((t > 0.0) & (e >= _SERIES_BELOW), t, 0.5)
        inv = 1.0 / ts - ts
        braces = ((1.0 + ts**4) * (0.5 * np.arctan(0.5 * inv) + 0.25 * pi)
                  - ts * ts * (inv + 2.0 * np.arctan(ts)))
        closed = (2.0 / pi) * braces / (1.0 - ts) ** 2
    series = np.zeros_like(e)
    for c in _SERIES_PI_COEFFICIENTS[::-1]:
        series = series * e + c / pi
    out = np.where(e < _SERIES_BELOW, series, closed)
    return np.where(t == 0.0, 1.0, out)


def fin_on_body_factor_slender(tau) -> np.ndarray:
    """K_B(W): lift carried onto the body by the panels over the isolated panels' lift.

    NACA Report 1307 eq. (21) [1]_ (slender-body theory), evaluated through
    its identity with eq. (14): K_B(W) = (1 + tau)^2 - K_W(B) (the total
    slender-body wing-body lift, Spreiter [4]_). 0 at tau = 0, 2 at tau = 1,
    rising monotonically.

    Parameters
    ----------
    tau : array_like
        r / s in [0, 1] [-].

    Returns
    -------
    numpy.ndarray
        K_B(W) [-]. Valid subsonically and transonically (slender body).
    """
    t = _tau(tau)
    return np.maximum((1.0 + t) ** 2 - body_on_fin_factor_slender(t), 0.0)


def barrowman_interference_factor(body_radius: float, span: float) -> float:
    """Barrowman's fin-body interference factor K_T(B) = 1 + r / (s + r) [-].

    ``span`` is the exposed span s from the body surface to the tip, so
    r / (s + r) is NACA 1307's tau. Barrowman [2]_ applies it to the fin
    normal force at the fin cp (no separate body term); OpenRocket does the
    same [3]_ (``cna *= 1 + tau``). It is about K_W(B) + a part of K_B(W):
    1.19 against K_W(B) = 1.16, (1 + tau)^2 = 1.42 at tau = 0.19.

    Parameters
    ----------
    body_radius : float
        r [m], > 0.
    span : float
        Exposed span s [m], >= 0.
    """
    for name, value in (("body_radius", body_radius), ("span", span)):
        if isinstance(value, bool) or not isinstance(value, numbers.Real) or not math.isfinite(
                value) or value < 0:
            raise InputError(f"{name} must be a finite number >= 0, got {value!r}")
    r, s = float(body_radius), float(span)
    if r + s == 0.0:
        return 1.0
    return 1.0 + r / (s + r)


# -- supersonic planar model (NACA 1307 eqs. 22-26, 66-70) ------------------------------------
def planar_model_start_mach(fin: FinSet) -> float:
    """Lowest Mach number of aerorep's supersonic (planar) K_B(W) [-].

    The larger of

    * NACA 1307's eq. (22) boundary, beta = c_r / s_e - tan Lambda_LE (the tip
      leading edge's Mach line meets the root behind its trailing edge, so the
      body sees only the root region's conical field);
    * the end of the transonic range for the root trailing edge, 1.2 /
      cos(Lambda_TE) (Anderson's M 1.2 applied to the Mach number normal to the
      edge, the rule of :func:`aerorep.aero.fins.supersonic_start_mach`): the
      strip ends on the Mach line of a supersonic trailing edge.

    The leading edge may be subsonic there (eq. (24)); the wing-alone lift that
    normalises K_B(W) is then aerorep's transonic fin bridge
    (:func:`_planar_factor`).
    """
    if not isinstance(fin, FinSet):
        raise InputError(f"fin must be a FinSet, got {type(fin).__name__}")
    t_le = fin.sweep / fin.span
    beta_22 = max(fin.root_chord / fin.span - t_le, 0.0)
    trailing = fin_aero.TRANSONIC_MACH[1] / math.cos(fin.trailing_edge_sweep_angle)
    return max(math.sqrt(1.0 + beta_22**2), trailing)


def _planar_pressure_integrals(fin: FinSet, beta, afterbody_length: float):
    """Integrals I = int int k and I_x = int int X k over the body strip, one panel.

    The body is the planar strip of width 2r between the panel roots. At
    distance e from one root (0 < e < 2r) and X behind the root leading edge,
    linear theory gives the carried-over loading Delta C_p / alpha = (4/pi) k,
    t = tan Lambda_LE, m = 1/t (NACA 1307 [1]_):

    * supersonic leading edge, beta > t (beta m > 1, eq. (23)):
      k = acos((X t + beta^2 e) / (beta (X + t e))) / sqrt(beta^2 - t^2), the
      supersonic source solution of the panel's root region, written here as
      2 asin(sqrt((beta - t)(X - beta e) / (2 beta (X + t e)))) /
      sqrt((beta - t)(beta + t)), finite at beta = t;
    * subsonic leading edge, beta < t (beta m < 1, eq. (24)):
      k = 2 (beta m)^(3/2) / (beta (beta m + 1)) sqrt((X/beta - e) / (e + m X))
      = (2 / (beta + t)) sqrt((X - beta e) / (X + t e));
    * both give eq. (25), k = sqrt((X - beta e)/(X + beta e)) / beta, at beta = t.

    The domain is the report's: from the Mach line of the root leading edge,
    X = beta e, to that of the root trailing edge, X = c_r + beta e, clipped at
    the end of the body X = c_r + afterbody_length (eq. (70)'s finite-afterbody
    form); a negative afterbody_length (>= -c_r) is a body of radius r that ends
    ahead of the root trailing edge (a boattail or a base under the fins).
    """
    beta = np.asarray(beta, dtype=float)[..., None, None]
    r, cr = fin.body_radius, fin.root_chord
    t = fin.sweep / fin.span
    end = cr + afterbody_length
    e_end = np.minimum(2.0 * r, end / beta)
    # the trailing-edge Mach line X = c_r + beta e reaches the body end at e_kink
    e_kink = np.clip(afterbody_length / beta, 0.0, e_end)
    v = _GX[:, None]
    lift = np.zeros(beta.shape[:-2])
    moment = np.zeros(beta.shape[:-2])
    # piece 1, 0 < e < e_kink, X up to c_r + beta e; piece 2, e_kink < e < e_end, X up to the
    # body end. e = e_a + (e_b - e_a) sin^2(pi v / 2) clusters the nodes at both ends: at e = 0
    # the strip integral has an e log(e) term (the kernel is conical, a function of X / e), and
    # at e = E / beta the strip vanishes like (E - beta e)^1.5.
    sin2 = np.sin(0.5 * math.pi * v) ** 2
    dsin2 = 0.5 * math.pi * np.sin(math.pi * v) * _GW[:, None]
    subsonic_edge = beta < t
    for e, je, clipped in (
            (e_kink * sin2, e_kink * dsin2, False),
            (e_kink + (e_end - e_kink) * sin2, (e_end - e_kink) * dsin2, True)):
        upper = end if clipped else cr + beta * e
        span_x = np.maximum(upper - beta * e, 0.0)
        w = _GX[None, :]
        x = beta * e + span_x * w * w  # the kernel starts like sqrt(X - beta e)
        jx = 2.0 * span_x * w * _GW[None, :]
        ahead = np.clip(x - beta * e, 0.0, None)
        behind = x + t * e
        behind = np.where(behind > 0.0, behind, 1.0)  # 0 only on an empty strip (ahead = 0)
        # eq. (23)/(25): supersonic leading edge
        q = np.maximum(beta - t, 0.0)
        z = np.sqrt(ahead / (2.0 * beta * behind))
        sq = np.sqrt(q)
        small = sq * z < 1e-8
        ratio = np.where(small, z,
                         np.arcsin(np.clip(sq * z, 0.0, 1.0)) / np.where(small, 1.0, sq))
        supersonic = 2.0 * ratio / np.sqrt(np.maximum(beta + t, 0.0))
        # eq. (24): subsonic leading edge
        subsonic = 2.0 / (beta + t) * np.sqrt(ahead / behind)
        kernel = np.where(subsonic_edge, subsonic, supersonic)
        weight = je * jx
        lift = lift + np.sum(kernel * weight, axis=(-2, -1))
        moment = moment + np.sum(kernel * x * weight, axis=(-2, -1))
    return lift, moment


def _planar_factor(fin: FinSet, mach, afterbody_length: float):
    """K_B(W) and the absolute x of its load by the planar model, M >= planar start.

    The strip's lift L_B(W) / (q alpha) = (8/pi) I (two panels, (4/pi) each) is
    the report's absolute carried-over load; it is divided by the lift of the
    two-panel wing alone, 2 A_panel C_L_alpha,W, with aerorep's C_L_alpha,W
    (:func:`aerorep.aero.fins.panel_normal_force_slope`): from the fin's own
    supersonic start that is the linear theory the report normalises by
    (:func:`aerorep.aero.fins.panel_lift_slope_ackeret_tip_cone`, or
    :func:`aerorep.aero.fins.panel_lift_slope_delta_stewart` for a delta), below it the
    fin's transonic bridge, so that K_B(W) times the fin lift the build-up uses
    is always the report's body load.
    """
    m = np.asarray(mach, dtype=float)
    beta = np.sqrt(m * m - 1.0)
    lift, moment = _planar_pressure_integrals(fin, beta, afterbody_length)
    wing = fin_aero.panel_normal_force_slope(fin, m, fin.planform_area)  # on the panels' area
    factor = (8.0 / math.pi) * lift / (2.0 * fin.planform_area * wing)
    x = fin.leading_edge + moment / np.where(lift > 0.0, lift, 1.0)
    return factor, np.where(lift > 0.0, x, fin.leading_edge)


def _check_afterbody(afterbody_length, fin: FinSet) -> float:
    if isinstance(afterbody_length, bool) or not isinstance(afterbody_length, numbers.Real):
        raise InputError(f"afterbody_length must be a number, got {afterbody_length!r}")
    value = float(afterbody_length)
    if not (math.isfinite(value) and value >= -fin.root_chord * (1.0 + 1e-12)):
        raise InputError(f"afterbody_length must be finite and >= -root_chord "
                         f"(-{fin.root_chord:g} m), got {value!r} m")
    return max(value, -fin.root_chord)


def carryover_afterbody_length(body: Body, fin: FinSet, rtol: float = _RADIUS_RTOL) -> float:
    """Signed length of the carry-over body behind the fins' root trailing edge [m].

    The body of NACA 1307's planar carry-over model [1]_ is the body of the
    fins' radius r (:attr:`~aerorep.vehicle.geometry.FinSet.body_radius`):

    * >= 0: the length of constant radius r behind the root trailing edge (the
      report's afterbody; it ends where the radius changes or at the base);
    * < 0 (down to -c_r): the body radius falls below r (a boattail, or the
      base) at this distance ahead of the root trailing edge, so the strip of
      width 2r that carries the panels' pressure ends there.

    Parameters
    ----------
    body : Body
    fin : FinSet
    rtol : float, optional
        Relative tolerance on radii [-].
    """
    if not isinstance(fin, FinSet):
        raise InputError(f"fin must be a FinSet, got {type(fin).__name__}")
    if not isinstance(body, Body):
        raise InputError(f"body must be a Body, got {type(body).__name__}")
    r = fin.body_radius
    low = r * (1.0 - rtol)
    x_le, x_te = fin.leading_edge, fin.root_trailing_edge
    # under the root: the first station behind the root leading edge where the radius < r
    for part in body.parts:
        if part.x_aft <= x_le or part.x_fore >= x_te:
            continue
        a, b = max(part.x_fore, x_le), min(part.x_aft, x_te)
        ra, rb = float(part.radius(a)), float(part.radius(b))
        if ra < low:
            return a - x_te
        if rb < low:
            if ra <= r * (1.0 + rtol):  # narrows from radius r: at its start
                return a - x_te
            for _ in range(60):  # radius monotone along a part: bisect for r(x) = r
                mid = 0.5 * (a + b)
                if float(part.radius(mid)) < r:
                    b = mid
                else:
                    a = mid
            return 0.5 * (a + b) - x_te
    if body.length < x_te:  # the base ahead of the root trailing edge
        return max(body.length, x_le) - x_te
    # behind the root: the constant-radius afterbody
    length = 0.0
    for part in body.parts:
        if part.x_aft <= x_te + 1e-12:
            continue
        same = (abs(part.fore_radius - r) <= rtol * r and abs(part.aft_radius - r) <= rtol * r)
        if not same:
            break
        length += part.x_aft - max(part.x_fore, x_te)
    return length


def _bridge(fin: FinSet, m: np.ndarray, low_value: float, which: int, afterbody: float):
    """Slender value up to M 1, planar value from the planar start, C1 Hermite between."""
    m_b = planar_model_start_mach(fin)
    out = np.full(m.shape, low_value)
    hi = m >= m_b
    if np.any(hi):
        out[hi] = _planar_factor(fin, m[hi], afterbody)[which]
    mid = (m > _SLENDER_UP_TO_MACH) & ~hi
    if np.any(mid):
        def planar(x):
            return _planar_factor(fin, x, afterbody)[which]
        y1 = float(planar(np.array(m_b)))
        d1 = float(fin_aero._forward_derivative(planar, np.array(m_b)))
        out[mid] = fin_aero._hermite(m[mid], _SLENDER_UP_TO_MACH, m_b, low_value, y1, 0.0, d1)
    return out


def fin_on_body_factor(fin: FinSet, mach, *, afterbody_length: float = 0.0) -> np.ndarray:
    """K_B(W) versus Mach: the fins' lift carried onto the body over the isolated fins' lift.

    * M <= 1: slender-body theory, :func:`fin_on_body_factor_slender` (NACA
      1307 eq. (21)). The report [1]_, USAF DATCOM [6]_ (section 4.3.1.2: its
      Fig. 4.3.1.2-10 subsonically, the afterbody and no-afterbody charts
      11A/B only supersonically) and OpenRocket's NACA 1307 model [5]_ use it
      at subsonic and transonic speeds whatever the afterbody: in slender-body
      theory the carry-over lift is complete at the station of largest span
      and the body behind it carries none;
    * M >= :func:`planar_model_start_mach`: the report's planar linear-theory
      model, K_B(W) = (8/pi) I / (2 A_panel C_L_alpha,W), I the pressure
      integral of :func:`_planar_pressure_integrals` (eqs. (23)-(25), the
      strip clipped at the body end, eq. (70)) and C_L_alpha,W the wing-alone
      lift of :func:`_planar_factor`;
    * between: a cubic Hermite bridge (slope 0 at M 1, the planar slope at
      its start). NACA 1307 keeps the slender-body value below the eq. (22)
      boundary and steps there; the bridge replaces that step.

    Without afterbody the planar strip loses the part of the root region's
    pressure field behind the body end; the loss vanishes as beta -> 0 with
    an afterbody of any length >= 0 (the strip then lies under the root), so
    the two regimes agree on the afterbody's role at M 1.

    Parameters
    ----------
    fin : FinSet
    mach : array_like
        Mach number, 0 to 6 [-].
    afterbody_length : float, optional
        Signed length of the body of radius r behind the fin root trailing
        edge [m] (:func:`carryover_afterbody_length`): 0 (default) for fins at
        the base; negative, down to -c_r, when the body of radius r ends ahead
        of the root trailing edge (fins over a boattail); lengths beyond
        2 beta r behave as an infinite afterbody.

    Returns
    -------
    numpy.ndarray
        K_B(W) [-], shaped like ``mach``. The planar model is the report's
        high-beta-A approximation; the tip Mach cone and the wake are not
        carried onto the afterbody.
    """
    if not isinstance(fin, FinSet):
        raise InputError(f"fin must be a FinSet, got {type(fin).__name__}")
    afterbody = _check_afterbody(afterbody_length, fin)
    m = fin_aero._check_mach(mach)
    low = float(fin_on_body_factor_slender(fin.body_radius / fin.semispan))
    flat = m.astype(float).ravel()
    return _bridge(fin, flat, low, 0, afterbody).reshape(m.shape)


def lifting_line_carryover_center_of_pressure(fin: FinSet) -> float:
    """Absolute x of the subsonic carry-over load [m], NACA 1307 appendix D.

    Each spanwise element of the panel's bound vortex, on the quarter-chord
    line, induces body lift weighted by Gamma(y) / y^2 (y from the body axis),
    with an elliptic Gamma = sqrt(1 - ((y - r)/s_e)^2):
    x = x_LE,root + c_r/4 + tan(Lambda_c/4) int Gamma (y - r)/y^2 dy / int Gamma / y^2 dy
    over r < y < r + s_e (eq. (D5) [1]_). This is the large-beta-A end of the
    report's chart 16; towards beta A = 0 the chart moves the load forward to
    the slender-body value, half the tip leading-edge offset behind the root
    leading edge (not modelled: chart data).
    """
    r, se = fin.body_radius, fin.span
    y = r + se * _GX
    gamma = np.sqrt(np.maximum(1.0 - ((y - r) / se) ** 2, 0.0))
    weight = _GW * gamma / (y * y)
    offset = float(np.sum(weight * (y - r)) / np.sum(weight))
    tan_quarter = (fin.sweep + 0.25 * fin.tip_chord - 0.25 * fin.root_chord) / se
    return fin.leading_edge + 0.25 * fin.root_chord + tan_quarter * offset


def carryover_center_of_pressure(fin: FinSet, mach, *,
                                 afterbody_length: float = 0.0) -> np.ndarray:
    """Absolute x of the body carry-over lift K_B(W) C_N,W [m from the nose tip] versus Mach.

    * M <= 1: NACA 1307 appendix D's lifting-line value,
      :func:`lifting_line_carryover_center_of_pressure` (the report's chart 16
      lies within about 10 % of the way from it to the slender-body value for
      beta A >= 2, the usual fin range; it moves forward as beta A -> 0,
      which is not modelled);
    * M >= :func:`planar_model_start_mach`: the centroid of the planar model's
      carried-over pressure (NACA 1307 eqs. (66)-(70)), between the root
      leading edge and the Mach line from the root trailing edge, clipped at
      the end of the body of radius r (which may lie under the root);
    * between: a cubic Hermite bridge, as in :func:`fin_on_body_factor`.

    Parameters
    ----------
    fin : FinSet
    mach : array_like
        Mach number, 0 to 6 [-].
    afterbody_length : float, optional
        As :func:`fin_on_body_factor` [m].

    Returns
    -------
    numpy.ndarray
        x [m], shaped like ``mach``.
    """
    if not isinstance(fin, FinSet):
        raise InputError(f"fin must be a FinSet, got {type(fin).__name__}")
    afterbody = _check_afterbody(afterbody_length, fin)
    m = fin_aero._check_mach(mach)
    low = lifting_line_carryover_center_of_pressure(fin)
    flat = m.astype(float).ravel()
    return _bridge(fin, flat, low, 1, afterbody).reshape(m.shape)
