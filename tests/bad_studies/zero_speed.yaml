# expect: zero_speed.yaml:5:23
# expect: speed_mps: vehicle `medium`: speed_mps = 0 is outside the allowed range: a finite value > 0 m/s
name: x
vehicle: medium
maneuver: {speed_mps: 0}
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}
