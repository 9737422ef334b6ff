# Evidence for the grau2002 report: the listing with the sign of B's rear term flipped,
# B = 1 - P(f1-f2) - Q(f3-f4) (the line read without its outer parentheses), beside the listing as printed.
# §5.3: the 7^4 = 2,401-run full factorial of the medium car (Tables 5.2-5.4).
name: flipped-b-factorial
description: Medium car; m, Iz, S.F. and krs each in 7 steps from -50 % to +50 % of nominal. B with its rear sign flipped.
vehicle: medium
model: {formulation: thesis_b_rear_sign_flipped, tire: piecewise, integrator: thesis, metrics: thesis}
evidence: true              # thesis_b_rear_sign_flipped is evidence for the report, not a model to choose
design:
  full_factorial:
    m: {span_pct: 50, steps: 7}
    iz: {span_pct: 50, steps: 7}
    sf: {span_pct: 50, steps: 7}
    krs: {span_pct: 50, steps: 7}
analysis:
  - kind: multiple            # Table 5.2
    name: table-5.2
    terms: [m, iz, sf, krs]
    responses: [y1, y2, y3, y4, y5, y6, y7, y8]
  - kind: multiple            # Table 5.3: m and Iz only, on the 7 x 7 = 49 runs with S.F. and krs
    name: table-5.3           # nominal (its printed F and R² are consistent with n = 49, not 2,401)
    terms: [m, iz]
    responses: [y3, y5, y6]
    at_nominal: [sf, krs]
  - kind: multiple            # Table 5.4: with every pairwise cross product
    name: table-5.4
    terms: [m, iz, sf, krs]
    interactions: pairwise
    responses: [y1, y2, y3, y4, y5, y6, y7, y8]
