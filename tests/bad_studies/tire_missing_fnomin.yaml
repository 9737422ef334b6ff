# expect: missing_fnomin.tir: FNOMIN:
# expect: needs FNOMIN, which the file does not give
name: x
vehicle: {preset: medium, tire: {front: ../bad_tires/missing_fnomin.tir}}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
