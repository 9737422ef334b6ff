# expect: not_a_number.tir:10: PDY1:
# expect: `1.05.3` is not a number
name: x
vehicle: medium
model: {tire: {front: ../bad_tires/not_a_number.tir}}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
