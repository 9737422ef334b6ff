name: frequency-response
description: ISO 7401 sinusoidal steer of the three presets at 0.5 deg road wheel, 0.1-4 Hz (Bode plots)
vehicle: [small, medium, suv]
maneuver: {kind: sine_steer, steer_deg: 0.5}
design:
  full_factorial:
    frequency_hz: {levels: [0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.4, 1.6, 1.8, 2.0, 2.5, 3.0, 3.5, 4.0]}
analysis:
  - kind: frequency_response
    name: characteristic-values
