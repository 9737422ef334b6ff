# Global sensitivity of the corrected physics (formulation: corrected): Sobol' indices of the eight
# responses over the dissertation's ranges, b ±15 %, m, Iz, S.F. and krs ±50 % (Tables 5.1 and 5.2).
name: corrected-sobol
description: Saltelli design on scrambled Sobol' points, 2^11 base samples, second order (24,576 runs), the corrected physics.
vehicle: medium
model: {formulation: corrected, tire: piecewise, integrator: thesis, metrics: thesis}
design:
  sobol:
    n: 2048
    second_order: true
    seed: 2002
    factors:
      b: {span_pct: 15}
      m: {span_pct: 50}
      iz: {span_pct: 50}
      sf: {span_pct: 50}
      krs: {span_pct: 50}
analysis:
  - kind: sobol
    name: sobol
    # a run with a wheel lifted still has its responses (the loads are clipped at zero); keeping
    # it keeps every base sample whole, and the status column says which runs they are
    include_status: [ok, wheel_lift, two_wheel_lift]
    responses: [y1, y2, y3, y4, y5, y6, y7, y8]
    seed: 2002
  - kind: sobol               # the rise and peak times are missing where a response never gets there in
    name: sobol-complete      # the window: the same indices on the base samples where every run has them
    include_status: [ok, wheel_lift, two_wheel_lift]
    responses: [y3, y4, y5, y6]
    drop_incomplete: true
    seed: 2002
