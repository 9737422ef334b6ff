# expect: ccd_unknown_alpha.yaml:7:12: alpha
# expect: not one of rotatable
name: t
vehicle: medium
design:
  central_composite:
    alpha: spherical
    factors:
      m: {span_pct: 50}
      iz: {span_pct: 50}
