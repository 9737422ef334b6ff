# expect: b_beyond_wheelbase.yaml:5:20
# expect: cg_to_rear_axle_m
# expect: must lie strictly between 0 and wheelbase_m
name: x
vehicle: ../bad_vehicles/b_beyond_wheelbase.yaml
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
