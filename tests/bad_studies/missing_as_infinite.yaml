# expect: missing_as_infinite.yaml:10:17
# expect: missing_as: `missing_as` must be a finite number
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}
analysis:
  - kind: simple
    missing_as: .inf
