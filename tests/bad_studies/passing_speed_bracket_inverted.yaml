# expect: passing_speed_bracket_inverted.yaml:5:53
# expect: the passing-speed bracket from 30 to 10 m/s at a resolution of 0.1 m/s needs 0 < from < to
name: x
vehicle: medium
maneuver: {kind: iso3888_1, passing_speed_from_mps: 30, passing_speed_to_mps: 10}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
