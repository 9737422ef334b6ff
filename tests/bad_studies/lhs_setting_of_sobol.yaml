# expect: lhs_setting_of_sobol.yaml:8:19: second_order
# expect: not a setting of a `latin_hypercube` design
name: t
vehicle: medium
design:
  latin_hypercube:
    n: 100
    second_order: true
    factors:
      m: {span_pct: 50}
      iz: {span_pct: 50}
