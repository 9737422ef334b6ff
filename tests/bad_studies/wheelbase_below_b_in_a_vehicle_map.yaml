# expect: wheelbase_below_b_in_a_vehicle_map.yaml:4:40
# expect: wheelbase_m: vehicle `medium`: cg_to_rear_axle_m = 1.65 must lie strictly between 0 and wheelbase_m = 1 m
name: x
vehicle: {preset: medium, wheelbase_m: 1.0}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
