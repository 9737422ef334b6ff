name: understeer
description: Step steer at 20 m/s, 0.25-4 deg road wheel, of the presets (normalized piecewise tire) and the real vehicles on CommonRoad's PAC2002 tire file and on the normalized tire - the secant understeer gradient over lateral acceleration
vehicle:
  [small, medium, suv, vehicles/ford-escort.yaml, vehicles/bmw-320i.yaml, vehicles/vw-vanagon.yaml,
   normalized-tires/ford-escort.yaml, normalized-tires/bmw-320i.yaml, normalized-tires/vw-vanagon.yaml]
design:
  full_factorial:
    steer_deg: {levels: [0.25, 0.5, 1, 1.5, 2, 3, 4]}
