# A Box-Behnken design in b, m and Iz with three centre points and the quadratic surface.
name: box-behnken-medium
description: Box-Behnken design in three factors (15 runs), quadratic surfaces of the steady responses.
vehicle: medium
design:
  box_behnken:
    center_points: 3
    factors:
      b: {span_pct: 15}
      m: {span_pct: 50}
      iz: {span_pct: 50}
analysis:
  - kind: quadratic
    name: surface
    responses: [y1, y2, y7, y8]
