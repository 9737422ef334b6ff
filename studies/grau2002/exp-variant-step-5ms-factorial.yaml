# Experiment: the 2,401-run factorial of Table 5.2 under one numerical variant of the listing as
# printed: time step 5 ms, four times the stated 1.25 ms.
name: exp-variant-step-5ms-factorial
description: Medium car, Table 5.2's 7^4 factorial of m, Iz, S.F. and krs, listing as printed, time step 5 ms.
vehicle: medium
model: {formulation: thesis, tire: piecewise, integrator: thesis, metrics: thesis}
maneuver: {speed_mps: 20, steer_deg: 2, duration_s: 10, step_s: 0.005}
design:
  full_factorial:
    m: {span_pct: 50, steps: 7}
    iz: {span_pct: 50, steps: 7}
    sf: {span_pct: 50, steps: 7}
    krs: {span_pct: 50, steps: 7}
analysis:
  - kind: multiple
    name: table-5.2
    terms: [m, iz, sf, krs]
    responses: [y1, y2, y3, y4, y5, y6, y7, y8]
