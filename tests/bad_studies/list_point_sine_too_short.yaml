# expect: list_point_sine_too_short.yaml:9:31
# expect: frequency_hz: vehicle `medium`, point 2: duration_s = 60 is shorter than the settling time
name: x
vehicle: medium
maneuver: {kind: sine_steer, frequency_hz: 0.5, duration_s: 60}
design:
  list:
    - {m: 1500, frequency_hz: 1}
    - {m: 1500, frequency_hz: 0.02}
