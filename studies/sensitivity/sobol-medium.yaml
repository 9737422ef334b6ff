# Sobol' indices of the step response of the medium car, corrected physics and classic RK4
# (the defaults), over the dissertation's ranges: b ±15 %, m, Iz, S.F. and krs ±50 %.
name: sobol-medium
description: Saltelli design, 2^10 base samples with second order (12,288 runs), five factors.
vehicle: medium
design:
  sobol:
    n: 1024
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
    responses: [y1, y2, y4, y7, y8]
