# A 500-point maximin Latin hypercube over the dissertation's ranges and the multiple regression
# of Table 5.2 fitted on it (the same model on a space-filling design instead of a 7^4 grid).
name: latin-hypercube-medium
description: 500-point maximin Latin hypercube in five factors; multiple and quadratic regressions.
vehicle: medium
design:
  latin_hypercube:
    n: 500
    maximin: true
    seed: 2002
    factors:
      b: {span_pct: 15}
      m: {span_pct: 50}
      iz: {span_pct: 50}
      sf: {span_pct: 50}
      krs: {span_pct: 50}
analysis:
  - kind: multiple
    name: multiple
    terms: [b, m, iz, sf, krs]
    responses: [y1, y2, y7, y8]
  - kind: quadratic
    name: surface
    responses: [y1, y2, y7, y8]
