# expect: maneuver_parameter.yaml:4:1
# expect: speed_mps
# expect: not a vehicle parameter
name: x
vehicle: ../bad_vehicles/maneuver_parameter.yaml
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
