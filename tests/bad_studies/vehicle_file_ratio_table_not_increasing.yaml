# expect: ratio_not_increasing.csv:4: steering_wheel_deg:
# expect: 60 does not increase (previous row 90)
name: x
vehicle: ../bad_vehicles/ratio_table_not_increasing.yaml
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
