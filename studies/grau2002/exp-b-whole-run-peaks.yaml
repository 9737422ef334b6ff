# Experiment: the b variation of the medium car with peaks searched over the whole run
# (metrics: iso7401) instead of the printed code's first 2.5 s. At b = -15 % the lateral velocity
# peaks at 2.67 s, outside the window, so the printed code has no peak time there.
name: exp-b-whole-run-peaks
description: Medium car, b +-15 % in 11 steps, listing as printed, response data searched over the whole run.
vehicle: medium
model: {formulation: thesis, tire: piecewise, integrator: thesis, metrics: iso7401}
design:
  one_at_a_time:
    b: {span_pct: 15, steps: 11}
analysis:
  - kind: simple
    name: table-5.1
    semi_log: [b]
    responses: [y1, y2, y3, y4, y5, y6, y7, y8]
