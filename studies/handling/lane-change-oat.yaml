name: lane-change-oat
description: The medium car's highest ISO 3888-1 passing speed, one at a time +-20 % (5 levels) of b, m, Iz, krs, krf and the driver's preview time and lag, with the simple and semi-log regressions of the passing speed
vehicle: medium
maneuver: {kind: iso3888_1, speed_mps: 15, passing_speed_from_mps: 5, passing_speed_to_mps: 45, passing_speed_resolution_mps: 0.05}
design:
  one_at_a_time:
    b: {span_pct: 20, steps: 5}
    m: {span_pct: 20, steps: 5}
    iz: {span_pct: 20, steps: 5}
    krs: {span_pct: 20, steps: 5}
    krf: {span_pct: 20, steps: 5}
    driver_preview_s: {span_pct: 20, steps: 5}
    driver_lag_s: {span_pct: 20, steps: 5}
analysis:
  - kind: simple
    name: linear
    responses: [max_passing_speed_mps]
  - kind: simple
    name: semi-log
    semi_log: [b, m, iz, krs, krf, driver_preview_s, driver_lag_s]
    responses: [max_passing_speed_mps]
