# expect: step_larger_than_duration.yaml:5:20
# expect: step_s: vehicle `medium`: duration_s = 10 must be a whole number (1 to 100000000) of step_s = 20
name: x
vehicle: medium
maneuver: {step_s: 20}
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}
