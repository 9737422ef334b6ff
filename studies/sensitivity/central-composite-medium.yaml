# A rotatable central composite design in m, Iz and S.F. (±50 % as coded ±1) and the full
# quadratic response surface of the steady responses, with its stationary points.
name: central-composite-medium
description: Rotatable CCD in three factors, 4 + 4 centre points (22 runs), quadratic surfaces.
vehicle: medium
design:
  central_composite:
    alpha: rotatable
    center_points: [4, 4]
    factors:
      m: {span_pct: 40}
      iz: {span_pct: 40}
      sf: {span_pct: 40}
analysis:
  - kind: quadratic
    name: surface
    responses: [y1, y2, y7, y8]
