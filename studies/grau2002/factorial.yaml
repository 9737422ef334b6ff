# The listing as printed (formulation: thesis), B with its own outer parentheses.
# §5.3: the 7^4 = 2,401-run full factorial of the medium car (Tables 5.2-5.4).
name: factorial
description: Medium car; m, Iz, S.F. and krs each in 7 steps of +-50 %, the listing as printed.
vehicle: medium
model: {formulation: thesis, tire: piecewise, integrator: thesis, metrics: thesis}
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
  # experiments on what the printed code would have put where a response is missing
  - kind: multiple            # its sentinel: `T(ii)=100` / `S(ii)=100` when never reached in the window
    name: exp-table-5.2-sentinel-100
    terms: [m, iz, sf, krs]
    responses: [y3, y5, y6]
    missing_as: 100
  - kind: multiple            # an unassigned element of a MATLAB array reads 0
    name: exp-table-5.2-missing-zero
    terms: [m, iz, sf, krs]
    responses: [y3, y5, y6]
    missing_as: 0
  - kind: multiple            # Table 5.3 over all 2,401 runs instead of the 49-run sub-grid
    name: exp-table-5.3-all-runs
    terms: [m, iz]
    responses: [y3, y5, y6]
