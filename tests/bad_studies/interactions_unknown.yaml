# expect: interactions_unknown.yaml:12:19
# expect: interactions: `all` is not one of none, pairwise
name: x
vehicle: medium
design:
  full_factorial:
    m: {span_pct: 50, steps: 3}
    iz: {span_pct: 50, steps: 3}
analysis:
  - kind: multiple
    terms: [m, iz]
    interactions: all
