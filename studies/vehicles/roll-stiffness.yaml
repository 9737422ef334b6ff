name: roll-stiffness
description: One at a time, krf and krs +-40 % about each vehicle's nominal, 1.5 deg step steer at 20 m/s (a_y about 3-5 m/s^2), the real vehicles on CommonRoad's load-sensitive PAC2002 tire file and on the normalized piecewise tires (whose force scales with the load only past the linear range, so the effect is small)
vehicle:
  [medium, vehicles/ford-escort.yaml, vehicles/bmw-320i.yaml, vehicles/vw-vanagon.yaml,
   normalized-tires/ford-escort.yaml, normalized-tires/bmw-320i.yaml, normalized-tires/vw-vanagon.yaml]
maneuver: {steer_deg: 1.5}
design:
  one_at_a_time:
    krf: {span_pct: 40, steps: 5}
    krs: {span_pct: 40, steps: 5}
