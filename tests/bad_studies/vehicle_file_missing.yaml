# expect: vehicle_file_missing.yaml:5:10
# expect: vehicle
# expect: cannot read the vehicle file
name: x
vehicle: ../bad_vehicles/no-such-car.yaml
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
