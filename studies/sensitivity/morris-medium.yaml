# Morris screening of the medium car over the dissertation's ranges, plus the speed: 40
# trajectories chosen as the most spread of 200 candidates (Campolongo 2007), 4 levels.
name: morris-medium
description: Morris elementary effects, 40 optimised trajectories of 6 factors (280 runs).
vehicle: medium
design:
  morris:
    trajectories: 40
    levels: 4
    optimised_from: 200
    seed: 2002
    factors:
      b: {span_pct: 15}
      m: {span_pct: 50}
      iz: {span_pct: 50}
      sf: {span_pct: 50}
      krs: {span_pct: 50}
      v: {min: 15, max: 30}
analysis:
  - kind: morris
    name: morris
    # a run with a wheel lifted still has its responses (the loads are clipped at zero); keeping
    # it keeps every base sample whole, and the status column says which runs they are
    include_status: [ok, wheel_lift, two_wheel_lift]
    responses: [y1, y2, y4, y7, y8]
