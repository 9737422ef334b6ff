# expect: sine_frequency_level_negative.yaml:8:19
# expect: frequency_hz: vehicle `medium`, level 2: frequency_hz = -1
name: x
vehicle: medium
maneuver: {kind: sine_steer, steer_deg: 0.2}
design:
  full_factorial:
    frequency_hz: {levels: [0.5, -1]}
