# expect: ccd_b_beyond_wheelbase.yaml:9:7: b
# expect: wheelbase_m
name: t
vehicle: medium
design:
  central_composite:
    alpha: rotatable
    factors:
      b: {min: 1.5, max: 2.6}
      m: {span_pct: 50}
