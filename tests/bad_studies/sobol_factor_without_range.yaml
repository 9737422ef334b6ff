# expect: sobol_factor_without_range.yaml:10:11: iz
# expect: needs a range
name: t
vehicle: medium
design:
  sobol:
    n: 1024
    factors:
      m: {span_pct: 50}
      iz: {}
