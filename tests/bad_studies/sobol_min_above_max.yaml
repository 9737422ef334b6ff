# expect: sobol_min_above_max.yaml:9:16: m
# expect: below max
name: t
vehicle: medium
design:
  sobol:
    n: 64
    factors:
      m: {min: 2000, max: 1000}
      iz: {span_pct: 50}
