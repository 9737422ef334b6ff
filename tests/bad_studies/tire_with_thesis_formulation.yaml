# expect: tire_with_thesis_formulation.yaml:5:22: formulation:
# expect: which serve the `corrected` formulation
name: x
vehicle: medium
model: {formulation: thesis, tire: {front: ../../data/tires/chrono-sedan-pac2002.tir, rear: ../../data/tires/chrono-sedan-pac2002.tir}}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
