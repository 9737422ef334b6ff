# The scale check: a 5-factor second-order Saltelli design with 2^14 base samples
# (196,608 runs), through the same runner, sharding, resume and merge as any study.
name: sobol-scale
description: 196,608-run second-order Saltelli design of the medium car (corrected, RK4).
vehicle: medium
design:
  sobol:
    n: 16384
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
