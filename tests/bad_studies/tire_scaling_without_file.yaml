# expect: tire_scaling_without_file.yaml:8:5: rear_tire_lmuy:
# expect: has no rear property-file tire
name: x
vehicle: medium
model: {tire: {front: ../../data/tires/chrono-sedan-pac2002.tir}}
design:
  one_at_a_time:
    rear_tire_lmuy: {span_pct: 10, steps: 3}
