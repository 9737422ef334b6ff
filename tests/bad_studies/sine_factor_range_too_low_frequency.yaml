# expect: sine_factor_range_too_low_frequency.yaml:9:15
# expect: frequency_hz: vehicle `medium`, lower end of the range: duration_s = 10 is shorter than the settling time
name: x
vehicle: medium
maneuver: {kind: sine_steer, duration_s: 10}
design:
  sobol:
    n: 8
    factors: {frequency_hz: {min: 0.01, max: 2}, m: {span_pct: 10}}
