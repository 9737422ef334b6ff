# expect: multiple_without_terms.yaml:10:5
# expect: terms: a `multiple` analysis needs `terms: [...]`
name: x
vehicle: medium
design:
  full_factorial:
    m: {span_pct: 50, steps: 3}
    iz: {span_pct: 50, steps: 3}
analysis:
  - kind: multiple
