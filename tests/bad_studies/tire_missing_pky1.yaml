# expect: missing_pky1.tir: PKY1:
# expect: needs PKY1
name: x
vehicle: medium
model: {tire: {rear: ../bad_tires/missing_pky1.tir}}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
