# Experiment: a numerical variant of the listing as printed: Magic Formula tire (Appendix A.2)
# instead of the piece-wise one. The report gives each Table 5.1 cell's range over the variants, and
# ties the one-at-a-time slopes to the Table 5.2 coefficients of
# exp-variant-magic-formula-factorial.
name: exp-variant-magic-formula-oat
description: Medium car, Table 5.1's one-at-a-time variations, listing as printed, Magic Formula tire.
vehicle: medium
model: {formulation: thesis, tire: magic_formula, integrator: thesis, metrics: thesis}
design:
  one_at_a_time:
    b: {span_pct: 15, steps: 11}
    m: {span_pct: 50, steps: 11}
    iz: {span_pct: 50, steps: 11}
    sf: {span_pct: 50, steps: 11}
    krs: {span_pct: 50, steps: 11}
analysis:
  - kind: simple
    name: table-5.1
    semi_log: [b]
    responses: [y1, y2, y3, y4, y5, y6, y7, y8]
