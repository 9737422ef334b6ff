name: sine-with-dwell
description: FMVSS 126 sine with dwell (0.7 Hz, 0.5 s dwell) of the presets and the real vehicles, 1.5 to 6.5 x A
vehicle: [small, medium, suv, vehicles/ford-escort.yaml, vehicles/bmw-320i.yaml, vehicles/vw-vanagon.yaml]
maneuver: {kind: sine_with_dwell}
design:
  full_factorial:
    amplitude_scale: {levels: [1.5, 3, 4.5, 6.5]}
