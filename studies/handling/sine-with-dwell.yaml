name: sine-with-dwell
description: FMVSS 126 sine with dwell (0.7 Hz, 0.5 s dwell) of the three presets, amplitude 1.5-6.5 x A of the slowly increasing steer
vehicle: [small, medium, suv]
maneuver: {kind: sine_with_dwell}
design:
  full_factorial:
    amplitude_scale: {levels: [1.5, 3, 4, 5, 6, 6.5]}
