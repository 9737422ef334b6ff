# expect: tire_file_not_found.yaml:5:23: front:
# expect: cannot read the tire property file `../bad_tires/no_such.tir`
name: x
vehicle: medium
model: {tire: {front: ../bad_tires/no_such.tir}}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
