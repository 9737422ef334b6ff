# expect: front_without_rear.yaml:1:1
# expect: rear_cornering_stiffness_n_per_rad
# expect: is missing
name: x
vehicle: ../bad_vehicles/front_without_rear.yaml
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
