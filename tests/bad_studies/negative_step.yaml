# expect: negative_step.yaml:5:20
# expect: step_s: vehicle `medium`: step_s = -0.001 is outside the allowed range: a finite value > 0 s
name: x
vehicle: medium
maneuver: {step_s: -0.001}
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}
