# Experiment: S.F. varied through the mass-centre height with the track held (S.F. = c/2h moves
# as 1/(1 + v)) instead of through the track, with B's rear sign flipped (thesis_b_rear_sign_flipped). Compared
# with Table 5.1's S.F. rows (see the report: with B's rear sign flipped only the height variation gives
# the published signs; under the listing's parentheses the track variation gives signs and sizes).
name: exp-sf-via-height-flipped-b-oat
description: One-at-a-time variation of the CG height (+-50 %, 11 steps, track held) for the three cars.
vehicle: [small, medium, suv]
model: {formulation: thesis_b_rear_sign_flipped, tire: piecewise, integrator: thesis, metrics: thesis}
evidence: true              # thesis_b_rear_sign_flipped is evidence for the report, not a model to choose
design:
  one_at_a_time:
    h: {span_pct: 50, steps: 11, hold_track: true}
analysis:
  - kind: simple
    name: table-5.1
    responses: [y1, y2, y3, y4, y5, y6, y7, y8]
