# expect: maneuver_dwell_longer_than_run.yaml:5:73
# expect: dwell_s = 4 leaves the run too short
name: x
vehicle: medium
maneuver: {kind: sine_with_dwell, steer_deg: 1, duration_s: 3, dwell_s: 4}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
