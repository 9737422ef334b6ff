# expect: missing_parameter.yaml:1:1
# expect: yaw_inertia_kgm2
# expect: a vehicle file without `preset` gives every vehicle parameter
name: x
vehicle: ../bad_vehicles/missing_parameter.yaml
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
