# expect: sine_frequency_level_negative.yaml:8:5
# expect: frequency_hz
name: x
vehicle: medium
maneuver: {kind: sine_steer, steer_deg: 0.2}
design:
  full_factorial:
    frequency_hz: {levels: [0.5, -1]}
