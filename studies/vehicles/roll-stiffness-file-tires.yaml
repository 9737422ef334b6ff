# With load-sensitive tires the roll-stiffness distribution moves the steady-state response: more
# front load transfer (krf up) lowers the front axle's cornering stiffness, so the car understeers
# more; with the normalized tires (Fy = Cα·tan α in the linear range, whatever the load) it moves a
# fifth as much (krf 0.5 to 1.5: yaw rate -7 % against -2 %). Both cars are the medium preset; the
# second runs on CommonRoad's PAC2002 tire.
name: roll-stiffness-file-tires
description: One at a time +-50 % (5 levels) of krf and krs, 2 deg step steer at 20 m/s (about 0.35 g), the medium car on the normalized piecewise tire and on CommonRoad's PAC2002 property file
vehicle:
  - medium
  - {preset: medium, name: medium-pac2002, tire: {front: tires/commonroad-pac2002.tir, rear: tires/commonroad-pac2002.tir}}
model: {formulation: corrected, tire: piecewise, integrator: rk4, metrics: iso7401}
maneuver: {speed_mps: 20, steer_deg: 2, duration_s: 10, step_s: 0.00125}
design:
  one_at_a_time:
    krf: {span_pct: 50, steps: 5}
    krs: {span_pct: 50, steps: 5}
analysis:
  - kind: simple
    responses: [steady_yaw_rate_radps, steady_vy_mps]
