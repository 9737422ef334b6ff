# expect: steer_95_deg.yaml:5:23
# expect: steer_deg: vehicle `medium`: steer_deg = 95 must lie strictly between -90 and 90 deg
name: x
vehicle: medium
maneuver: {steer_deg: 95}
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}
