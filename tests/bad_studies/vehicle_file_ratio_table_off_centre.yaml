# expect: ratio_table_off_centre.yaml:4:17: steering_ratio:
# expect: differs from the on-centre ratio 16 of the steering-ratio table
name: x
vehicle: ../bad_vehicles/ratio_table_off_centre.yaml
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
