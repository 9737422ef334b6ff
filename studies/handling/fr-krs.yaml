name: fr-krs
description: one-at-a-time variation of krs (+-20 %, 5 levels) on the frequency response of the medium car, 2 deg road wheel
vehicle: medium
maneuver: {kind: sine_steer, steer_deg: 2}
design:
  full_factorial:
    krs: {span_pct: 20, steps: 5}
    frequency_hz: {levels: [0.1, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 1.7, 2.0, 2.5, 3.0]}
analysis:
  - kind: frequency_response
    name: characteristic-values
