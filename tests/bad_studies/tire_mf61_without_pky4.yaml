# expect: mf61_without_pky4.tir: PKY4:
# expect: needs PKY4
name: x
vehicle: medium
model: {tire: {front: ../bad_tires/mf61_without_pky4.tir}}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
