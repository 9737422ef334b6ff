# expect: sobol_one_factor.yaml:9:7: factors
# expect: at least 2 factors
name: t
vehicle: medium
design:
  sobol:
    n: 1024
    factors:
      m: {span_pct: 50}
