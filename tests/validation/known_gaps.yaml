# Where aerorep's normal-force methods do not yet meet a validation case's allowance.
# Each entry is a strict expected failure in test_validation.py: when a method improves
# enough for the comparison to pass, the test fails and the entry must be removed.
# Numbers: RMS error (C_N_alpha in 1/rad, CP in calibres) and failing points, measured
# 2026-12-15 with the methods of aerorep.aero at that date (the supersonic fin lift by
# the reverse-flow theorem, aerorep.aero.fins.panel_lift_slope_ackeret_tip_cone, and a
# delta's by its linear theory, panel_lift_slope_delta_stewart; the body's cross-flow lift
# developing along the body, aerorep.aero.body.crossflow_development_impulsive_flow, whose
# one length was calibrated on the two fins-off Arcas Robin cases: the short one is below,
# the long one now passes).
#
# Arcas Robin, fins on (NASA TN D-4013/4014). C_N_alpha meets the issue's 5 % from Mach 1.5
# up on both models. The fin increment (fins-on minus fins-off) is within -1 to +3 % of the
# tunnel's at M 1.8-2.3 on the long model, but 20-60 % high at Mach 0.6-0.95 with NACA
# Report 1307's slender-body carry-over K_B(W), which every source we found keeps
# subsonically (see aerorep.aero.interference), where the tunnel's fins-on slope falls
# from M 0.6 to 0.9 and jumps at M 1.0. TN D-4013's readings (M 0.6-1.2) are also
# asymmetric in alpha: through one intercept, their slope at alpha < 0 is shallower than
# the one at alpha > 0 by 8 to 31 % of the fitted slope at M 0.6-0.9 (fins on; much more fins off), against at most 4 % for
# aerorep's symmetric model over the same angles and within 12 % for TN D-4014's supersonic
# fins-on readings (the validation report's "asymmetry" columns; SOURCE.md). Against the slope at
# alpha > 0 alone aerorep is +7 and +9 % at M 0.6, +18 to +28 % at M 0.8-0.9.
arcas-robin-short/cn_alpha_subsonic: "M 0.6: C_N_alpha 1.95/rad (18 %) high: +7 % against the readings' slope at alpha > 0, +37 % against their slope at alpha < 0, shallower by 28 % of the fitted slope (aerorep's own two slopes over the same angles differ by 3 %); NACA 1307's subsonic carry-over K_B(W) is the term in doubt"
arcas-robin-short/cn_alpha_transonic: "M 0.8-0.95: 3 of 5 readings outside 10 % (+20 to +36 %), RMS 2.5/rad; +20 to +28 % against the readings' slope at alpha > 0 (their slope at alpha < 0 is shallower by 31 and 18 % of the fitted slope at M 0.8 and 0.9); M 1.0 and 1.2 within (-6.9 and -0.4 %)"
arcas-robin-short/cp_subsonic: "M 0.6: CP 1.05 calibre aft of the tunnel's (allowance 0.5); follows the fin over-prediction"
arcas-robin-short/cp_transonic: "M 0.8-0.95: 3 of 5 outside 0.5 calibre, worst 1.82 calibre aft; M 1.0 and 1.2 within (0.23 and 0.42 forward)"
arcas-robin-short/cp_supersonic: "M 4.63: 0.42 calibre aft (allowance 0.25); M 1.5-3.96 within 0.20, RMS 0.21 calibre"
arcas-robin-long/cn_alpha_subsonic: "M 0.6: C_N_alpha 2.4/rad (21 %) high, as on the short model: +9 % against the readings' slope at alpha > 0, +39 % against their slope at alpha < 0 (shallower by 25 % of the fitted slope)"
arcas-robin-long/cn_alpha_transonic: "M 0.8 and 0.9: +31 and +23 % (allowance 10 %), +20 and +18 % against the readings' slope at alpha > 0 (their alpha < 0 slope shallower by 21 and 8 % of the fitted slope); M 1.0 and 1.2 within (-9.7 and +5.3 %), RMS 2.3/rad"
arcas-robin-long/cp_subsonic: "M 0.6: CP 1.01 calibre aft (allowance 0.5)"
arcas-robin-long/cp_transonic: "M 0.8-1.0: 3 of 4 outside 0.5 calibre, worst 2.7 calibre aft; M 1.2 within (0.31)"
arcas-robin-long/cp_supersonic: "M 1.8, 2.3, 2.96: 0.43, 0.34 and 0.25 calibre forward, M 4.63 0.27 aft (allowance 0.25), RMS 0.30 calibre; the fin increment is within 3 % of the tunnel's at M 1.8-2.3, so the forward CP points to the body, whose fins-off C_N_alpha is 6 % high at M 1.8"
# Arcas Robin, fins off
arcas-robin-short-fins-off/cn_alpha_transonic: "M 0.9 and 0.95: -43 and -51 % (the tunnel's fins-off slopes jump from 1.4 at M 0.8 to 2.4-2.9 and back to 1.6 at M 1.0); M 0.8, 1.0, 1.2 within their allowance"
arcas-robin-short-fins-off/cn_alpha_supersonic: "M 1.5 and 1.8: +23 and +14 % (the cross-flow lift inside +-4 deg is still larger than the tunnel's; +12 and +10 % against the readings' slope at alpha > 0, whose alpha < 0 slope is shallower by 20 and 9 % of the fitted slope); M 2.3-4.63 within -6 to +9 %, RMS 0.31/rad"
arcas-robin-short-fins-off/cn_high_alpha: "5 of 36 points outside 0.05 + reading + 10 %, RMS 0.22: at M 4.63 and 6-8 deg 24-30 % low (the tunnel's non-linear lift there is inviscid, which the cross-flow term does not model), and 12-14 % at three other points"
# Parametric fin-body (probably J. M. Allen, NASA/TM-2001-210652)
parametric-fin-body-fin5/cn_vs_mach: "3 of 8 outside 10 % + reading: 16-33 % high at M 0.6-1.2 (fins and carry-over); supersonically inside the allowance, which adds the tunnel's C_N at 0 deg, but still +25 % at M 1.6, +14 % at M 2 and +11 % at M 2.3 (+2 to +3 % at M 2.96-3.95)"
parametric-fin-body-fin5/cn_vs_mach peers: "RMS 0.15 on OpenRocket 15.03's 7 points against its 0.13 (0.14 on all 8): we lose subsonically, win supersonically (OpenRocket -24 to -33 %)"
parametric-fin-body-fin5/cm_subsonic_transonic: "1 of 3 outside (M 0.9, 0.61 against 0.51 allowed), RMS 0.52; follows the subsonic fin over-prediction"
parametric-fin-body-fin5/cm_subsonic_transonic peers: "RMS 0.52 against OpenRocket 15.03's 0.13 at M <= 1.2"
# Sooy & Schmidt finned body, M 2.01, to 30 deg (its 75 deg delta fins have a subsonic
# leading edge: no Busemann non-linearity, aerorep.aero.fins._aerorep_nonlinear_terms)
sooy-finned-body/cn_vs_alpha peers: "RMS 0.114 against AP98 0.084 (DATCOM 97 0.25, beaten): -3 to -5 % at 14-20 deg, +2.6 to +4.5 % at 24-28 deg"
sooy-finned-body/cm_vs_alpha peers: "RMS 0.97 against AP98 0.33 and DATCOM 97 0.51: 13 to 33 % too negative from 10 deg (the fins' share at high alpha; no body-vortex downwash on the fins). The fins' delta linear theory (aerorep.aero.fins.panel_lift_slope_delta_stewart, since 2026-12-15) puts their load at the conical centroid; the Mach 0.8-4.6 bridge it replaced had it 0.11 root chord forward and matched better here (RMS 0.66)"
sooy-finned-body/cp_vs_alpha: "3 of 7 outside: 0.31, 0.33 and 0.29 calibre aft at 15, 20 and 25 deg (allowance 0.25); 0-10 deg within 0.11 (0 deg was 0.26 forward before the delta linear theory), RMS 0.23 calibre"
sooy-finned-body/cp_vs_alpha peers: "RMS 0.23 calibre against DATCOM 97 0.10 and AP98 0.12"
# Arcas Robin, fins canted 2 deg: the rolling moment at alpha 0 (NASA TN D-4013/4014 as
# digitised by MAPLEAF). Slender-body interference in roll (aerorep.aero.roll.
# roll_interference_factor, since 2026-12-15) brought the subsonic prediction from 65-115 %
# above the readings to -4 to +26 %; what is left follows the panel slope, which is +18 to +28 %
# above the pitch readings' alpha > 0 slope at M 0.8-0.95 on the same model. Faster than
# sound the factor is kept only on the strips inside the Mach cone of the root leading edge
# (aerorep.aero.roll.roll_junction_cone_fraction, since 2026-12-15), so it fades with Mach
# as the readings do (measured C_l over aerorep's independent panels: 0.49-0.50 at M 1.2,
# 0.67 at 1.5, 0.81-0.84 at 1.8, 0.87-0.89 at 2.3, 0.92 at 2.96; the factor 0.62, 0.69,
# 0.76, 0.84, 0.89): the long model's supersonic points all pass since. At M 1.2, inside
# the transonic bridge to the fin theory's supersonic start (M 1.39), the readings sit below
# even the slender-body value (0.59).
arcas-robin-short-cant/cl_subsonic_transonic: "4 of 6 outside 0.02 + 10 %: +23 to +26 % at M 0.8-0.95 (the panel slope), +24 % at M 1.2 (below the slender-body value in the tunnel); M 0.6 +9 %, M 1.0 -0.4 %"
arcas-robin-short-cant/cl_supersonic: "1 of 5 outside 0.01 + 10 %: +42 % at M 4.63, where the short model's reading is 31 % below the long model's with the same fins (the long model's is within 1.4 %); M 1.8-3.96 within (-9.4 to -2.9 %)"
arcas-robin-long-cant/cl_subsonic_transonic: "2 of 5 outside 0.02 + 10 %: +22 % at M 0.9, +28 % at M 1.2 (below the slender-body value in the tunnel); M 0.6, 0.8, 1.0 within (+0.4, +9, -4 %)"
