# expect: unknown_tire.yaml:5:15
# expect: tire: unknown variant `magik`, expected `piecewise` or `magic_formula` (did you mean `piecewise`?)
name: x
vehicle: medium
model: {tire: magik}
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}
