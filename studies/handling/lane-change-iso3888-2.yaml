name: lane-change-iso3888-2
description: ISO 3888-2 obstacle avoidance of the three presets with the pure-pursuit driver at its defaults, 40 to 90 km/h, and each vehicle's highest passing speed (bisection over 5-45 m/s to 0.1 m/s)
vehicle: [small, medium, suv]
maneuver: {kind: iso3888_2, passing_speed_from_mps: 5, passing_speed_to_mps: 45}
design:
  full_factorial:
    speed_mps: {levels: [11.111, 13.889, 16.667, 19.444, 22.222, 25]}
