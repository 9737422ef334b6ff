# expect: iso3888_body_wider_than_the_lane.yaml:4:44
# expect: vehicle_width_m = 3.2 m does not fit the iso3888_2 course's narrowest lane, 3.000 m
name: x
vehicle: {preset: medium, vehicle_width_m: 3.2}
maneuver: {kind: iso3888_2}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
