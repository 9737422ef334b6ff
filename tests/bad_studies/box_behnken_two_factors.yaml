# expect: box_behnken_two_factors.yaml:8:7: factors
# expect: at least 3 factors
name: t
vehicle: medium
design:
  box_behnken:
    factors:
      m: {span_pct: 50}
      iz: {span_pct: 50}
