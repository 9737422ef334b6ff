# Experiment: a numerical variant of the listing as printed: time step 0.625 ms, half the stated
# 1.25 ms. The report gives each Table 5.1 cell's range over the variants, and ties the
# one-at-a-time slopes to the Table 5.2 coefficients of exp-variant-step-0.625ms-factorial.
name: exp-variant-step-0.625ms-oat
description: Medium car, Table 5.1's one-at-a-time variations, listing as printed, time step 0.625 ms.
vehicle: medium
model: {formulation: thesis, tire: piecewise, integrator: thesis, metrics: thesis}
maneuver: {speed_mps: 20, steer_deg: 2, duration_s: 10, step_s: 0.000625}
design:
  one_at_a_time:
    b: {span_pct: 15, steps: 11}
    m: {span_pct: 50, steps: 11}
    iz: {span_pct: 50, steps: 11}
    sf: {span_pct: 50, steps: 11}
    krs: {span_pct: 50, steps: 11}
analysis:
  - kind: simple
    name: table-5.1
    semi_log: [b]
    responses: [y1, y2, y3, y4, y5, y6, y7, y8]
