# expect: maneuver_negative_frequency.yaml:5:60
# expect: frequency_hz
name: x
vehicle: medium
maneuver: {kind: sine_steer, steer_deg: 0.2, frequency_hz: -1}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
