# expect: at_nominal_not_varied.yaml:12:17
# expect: at_nominal: `rear_roll_stiffness_coeff` is not varied in this design (varied: mass_kg, yaw_inertia_kgm2)
name: x
vehicle: medium
design:
  full_factorial:
    m: {span_pct: 50, steps: 3}
    iz: {span_pct: 50, steps: 3}
analysis:
  - kind: multiple
    terms: [m, iz]
    at_nominal: [krs]
