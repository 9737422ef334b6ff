# expect: levels_b_beyond_wheelbase.yaml:7:8
# expect: b: vehicle `medium`, level 3: cg_to_rear_axle_m = 4 must lie strictly between 0 and wheelbase_m = 2.75 m
name: x
vehicle: medium
design:
  one_at_a_time:
    b: {levels: [1.0, 1.5, 4.0]}
