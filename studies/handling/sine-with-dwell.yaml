name: sine-with-dwell
description: FMVSS 126 sine with dwell (0.7 Hz, 0.5 s dwell) of the three presets, the series of S7.9.4 (1.5 x A upwards in 0.5 x A steps to 270 deg of steering wheel; a scale past a vehicle's final run commands the final run)
vehicle: [small, medium, suv]
maneuver: {kind: sine_with_dwell}
design:
  full_factorial:
    amplitude_scale: {levels: [1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11]}
