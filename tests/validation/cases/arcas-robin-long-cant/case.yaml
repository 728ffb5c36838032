# Validation case: Arcas Robin wind-tunnel model, long (configuration 2), fins canted 2 deg:
# the rolling moment against Mach number at zero angle of attack.
# Schema: tests/validation/README.md. Sources and approximations: SOURCE.md.
name: arcas-robin-long-cant
title: Arcas Robin wind-tunnel model, long (configuration 2), rolling moment with fins canted 2 deg
vehicle: vehicle.yaml
method_set: aerorep
calibre: 2.25 in                   # reference diameter of the reports
body_length: 1.3589 m         # length_m in ../arcas-robin-long's json; checked against vehicle.yaml
flow:
  mach: [0.6, 0.8, 0.9, 1.0, 1.2, 1.5, 1.8, 2.3, 3.96, 4.63]
  reynolds_per_metre: 9.8e6
  alpha: 0 deg
  fins: 4, each canted 2 deg in the same rolling sense
files:
  - {file: StaticStabilityLongClCant.csv, sha256: 7d29092b4f1de81f594fda45f19ad944e334929bbba7d9ec966f425e3c07b533}
  # cant, angle of attack and Mach numbers of the runs (StaticStabilityLongFinsCant)
  - {file: StaticStabilityCases.mapleaf, sha256: ee702d685d771e920ef0d7f971aadc2dddc0b61b78a55ae1f770e44fffe10328}
comparisons:
  - name: cl_subsonic_transonic
    kind: points
    quantity: Cl
    description: >-
      Rolling-moment coefficient C_l (on q S d, S and d of the 2.25-in body) at alpha 0 with
      the four fins canted 2 deg, Mach 0.6, 0.8, 0.9, 1.0, 1.2 (NASA TN D-4013, as digitised by MAPLEAF):
      aerorep's Cl_cant, the strip integral of the canted panels times slender-body
      theory's interference in roll (aerorep.aero.roll.roll_interference_factor).
    reference:
      format: csv
      file: StaticStabilityLongClCant.csv
      x: Mach
      y: Cl
      x_is: mach
      alpha_deg: 0
      mach_range: [0.5, 1.3]
    expected_points: 5
    tolerance:
      relative: 0.10
      absolute: 0.02
      reason: >-
        No target in the issue for the rolling moment. 10 %: the tunnel's own scatter: the two models carry the same fins, boattail and base, so their C_l should agree, and the readings of the two differ by 2 to 12 % (31 % at Mach 4.63; SOURCE.md). Plus 0.02, the reading of a plotted symbol (TN D-4013, whose coarse grid the C_N readings of the same report carry to +-0.02); MAPLEAF states no reading uncertainty and that of the C_l plots is not known.
  - name: cl_supersonic
    kind: points
    quantity: Cl
    description: >-
      C_l as above at Mach 1.5, 1.8, 2.3, 3.96, 4.63 (NASA TN D-4014, as digitised by MAPLEAF):
      aerorep keeps slender-body theory's interference on the strips inside the Mach cone
      of the root leading edge and none outside it (aerorep.aero.roll.roll_junction_cone_fraction),
      so the interference fades with Mach as the readings show up to about Mach 3.
    reference:
      format: csv
      file: StaticStabilityLongClCant.csv
      x: Mach
      y: Cl
      x_is: mach
      alpha_deg: 0
      mach_range: [1.4, 5.0]
    expected_points: 5
    tolerance:
      relative: 0.10
      absolute: 0.01
      reason: >-
        No target in the issue for the rolling moment. 10 %: the tunnel's own scatter: the two models carry the same fins, boattail and base, so their C_l should agree, and the readings of the two differ by 2 to 12 % (31 % at Mach 4.63; SOURCE.md). Plus 0.01, the reading of a plotted symbol (TN D-4014, whose C_N readings carry +-0.01); MAPLEAF states no reading uncertainty and that of the C_l plots is not known.
