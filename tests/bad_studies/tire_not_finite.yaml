# expect: not_finite.tir:9: PCY1:
# expect: NaN is not a finite number
name: x
vehicle: medium
model: {tire: {front: ../bad_tires/not_finite.tir}}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
