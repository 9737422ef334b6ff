# expect: ratio_not_a_number.csv:3: ratio:
# expect: `quick` is not a finite number
name: x
vehicle: ../bad_vehicles/ratio_table_not_a_number.yaml
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
