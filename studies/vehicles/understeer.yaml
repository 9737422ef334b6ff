name: understeer
description: Step steer at 20 m/s, 0.25-4 deg road wheel, of the presets and the real vehicles (normalized piecewise tires) - the secant understeer gradient over lateral acceleration
vehicle: [small, medium, suv, vehicles/ford-escort.yaml, vehicles/bmw-320i.yaml, vehicles/vw-vanagon.yaml]
design:
  full_factorial:
    steer_deg: {levels: [0.25, 0.5, 1, 1.5, 2, 3, 4]}
