# expect: ramp_rate_zero_in_a_vehicle_map.yaml:4:45
# expect: steer_rate_degps: vehicle `medium`: a ramp_steer needs steer_rate_degps > 0 (found 0)
name: x
vehicle: {preset: medium, steer_rate_degps: 0}
maneuver: {kind: ramp_steer}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
