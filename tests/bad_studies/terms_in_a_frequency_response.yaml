# expect: terms_in_a_frequency_response.yaml:12:12
# expect: terms: `terms` does not apply to a `frequency_response` analysis
name: x
vehicle: medium
maneuver: {kind: sine_steer, steer_deg: 0.5}
design:
  full_factorial:
    m: {levels: [1400, 1500]}
    frequency_hz: {levels: [0.5, 1]}
analysis:
  - kind: frequency_response
    terms: [m]
