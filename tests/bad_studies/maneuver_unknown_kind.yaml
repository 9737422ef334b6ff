# expect: maneuver_unknown_kind.yaml:5:18
# expect: kind
name: x
vehicle: medium
maneuver: {kind: sine_stear}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
