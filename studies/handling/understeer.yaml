name: understeer
description: ISO 4138 constant-speed ramp steer of the three presets (0.25 deg/s road wheel to 2 deg)
vehicle: [small, medium, suv]
maneuver: {kind: ramp_steer, steer_deg: 2, steer_rate_degps: 0.25}
design:
  list:
    - {v: 20}
