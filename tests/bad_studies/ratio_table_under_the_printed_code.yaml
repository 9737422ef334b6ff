# expect: ratio_table_under_the_printed_code.yaml:5:8: steering_ratio_table:
# expect: the printed code steers by a constant ratio
name: x
vehicle: ../bad_vehicles/ratio_rising.yaml
model: {formulation: thesis, integrator: thesis, metrics: thesis}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
