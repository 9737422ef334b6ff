name: frequency-response
description: ISO 7401 sinusoidal steer at 0.5 deg road wheel, 0.2-3 Hz, of the presets and the real vehicles
vehicle: [small, medium, suv, vehicles/ford-escort.yaml, vehicles/bmw-320i.yaml, vehicles/vw-vanagon.yaml]
maneuver: {kind: sine_steer, steer_deg: 0.5}
design:
  full_factorial:
    frequency_hz: {levels: [0.2, 0.5, 0.8, 1.0, 1.5, 2.0, 3.0]}
