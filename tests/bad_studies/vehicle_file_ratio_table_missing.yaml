# expect: ratio_table_missing.yaml:4:23: steering_ratio_table:
# expect: cannot read the steering-ratio table `no_such_table.csv`
name: x
vehicle: ../bad_vehicles/ratio_table_missing.yaml
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
