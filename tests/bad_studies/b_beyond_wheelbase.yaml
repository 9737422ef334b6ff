# expect: b_beyond_wheelbase.yaml:4:46
# expect: cg_to_rear_axle_m: vehicle `medium`: cg_to_rear_axle_m = 3.5 must lie strictly between 0 and wheelbase_m = 2.75 m
name: x
vehicle: {preset: medium, cg_to_rear_axle_m: 3.5}
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}
