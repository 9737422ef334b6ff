# expect: ratio_table_varies_steering_ratio.yaml:7:21: steering_ratio:
# expect: with a table, the table sets the ratio
name: x
vehicle: ../bad_vehicles/ratio_rising.yaml
design:
  one_at_a_time:
    steering_ratio: {span_pct: 10, steps: 3}
