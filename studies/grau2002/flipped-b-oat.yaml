# Evidence for the grau2002 report: the listing with the sign of B's rear term flipped,
# B = 1 - P(f1-f2) - Q(f3-f4) (the line read without its outer parentheses), beside the listing as printed.
# §5.1-5.2: each parameter varied alone in 11 steps for the three cars (Figures 5.1-5.40,
# Table 5.1, eqs. 5.1-5.8): b by +-15 %, the others by +-50 % (§4.3, p. 38).
name: flipped-b-oat
description: One-at-a-time variations of b, m, Iz, S.F. and krs for the small, medium and SUV cars, B with its rear sign flipped.
vehicle: [small, medium, suv]
model: {formulation: thesis_b_rear_sign_flipped, tire: piecewise, integrator: thesis, metrics: thesis}
evidence: true              # thesis_b_rear_sign_flipped is evidence for the report, not a model to choose
design:
  one_at_a_time:
    b: {span_pct: 15, steps: 11}
    m: {span_pct: 50, steps: 11}
    iz: {span_pct: 50, steps: 11}
    sf: {span_pct: 50, steps: 11}
    krs: {span_pct: 50, steps: 11}
analysis:
  - kind: simple              # Table 5.1 (slope, r²) and eqs. 5.1-5.8 (semi-log fits for b)
    name: table-5.1
    semi_log: [b]
    responses: [y1, y2, y3, y4, y5, y6, y7, y8]
  - kind: simple              # b fitted linearly too, to compare with its semi-log fit (§6.3)
    name: b-linear
    responses: [y1, y2, y3, y4, y5, y6, y7, y8]
