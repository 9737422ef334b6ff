# expect: derivatives_without_parameters.yaml:9:5
# expect: parameters: a `derivatives` analysis needs `parameters: [...]`
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 3}
analysis:
  - kind: derivatives
