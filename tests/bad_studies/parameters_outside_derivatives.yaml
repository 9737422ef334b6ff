# expect: parameters_outside_derivatives.yaml:10:17
# expect: parameters: `parameters` belongs to `derivatives` analyses
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 3}
analysis:
  - kind: simple
    parameters: [m]
