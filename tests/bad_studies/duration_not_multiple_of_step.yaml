# expect: duration_not_multiple_of_step.yaml:5:24
# expect: duration_s: vehicle `medium`: duration_s = 1.0001 must be a whole number (1 to 100000000) of step_s = 0.00125
name: x
vehicle: medium
maneuver: {duration_s: 1.0001}
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}
