# expect: negative_front_stiffness.yaml:4:38
# expect: front_cornering_stiffness_n_per_rad
# expect: outside the allowed range
name: x
vehicle: [medium, ../bad_vehicles/negative_front_stiffness.yaml]
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
