# expect: sobol_n_not_power_of_two.yaml:7:8: n
# expect: not a power of two
name: t
vehicle: medium
design:
  sobol:
    n: 1000
    factors:
      m: {span_pct: 50}
      iz: {span_pct: 50}
