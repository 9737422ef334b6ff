# expect: sobol_analysis_on_factorial.yaml:10:11: kind
# expect: needs a `sobol` design
name: t
vehicle: medium
design:
  full_factorial:
    m: {span_pct: 50, steps: 3}
    iz: {span_pct: 50, steps: 3}
analysis:
  - kind: sobol
