# expect: sobol_confidence_above_one.yaml:13:17: confidence
# expect: between 0 and 1
name: t
vehicle: medium
design:
  sobol:
    n: 64
    factors:
      m: {span_pct: 50}
      iz: {span_pct: 50}
analysis:
  - kind: sobol
    confidence: 95
