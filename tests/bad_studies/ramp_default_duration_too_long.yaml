# expect: ramp_default_duration_too_long.yaml:5:62
# expect: steer_rate_degps: vehicle `medium`: the maneuver's default duration: duration_s = 1000000000 must be a whole number
name: x
vehicle: medium
maneuver: {kind: ramp_steer, steer_deg: 1, steer_rate_degps: 0.000000001}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
