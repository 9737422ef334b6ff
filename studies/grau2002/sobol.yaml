# Global sensitivity of the listing as printed (formulation: thesis): Sobol' indices of the eight
# responses over the dissertation's ranges, b ±15 %, m, Iz, S.F. and krs ±50 % (Tables 5.1 and 5.2).
name: sobol
description: Saltelli design on scrambled Sobol' points, 2^11 base samples, second order (24,576 runs), the listing as printed.
vehicle: medium
model: {formulation: thesis, tire: piecewise, integrator: thesis, metrics: thesis}
design:
  sobol:
    n: 2048
    second_order: true
    seed: 2002
    factors:
      b: {span_pct: 15}
      m: {span_pct: 50}
      iz: {span_pct: 50}
      sf: {span_pct: 50}
      krs: {span_pct: 50}
analysis:
  - kind: sobol
    name: sobol
    # a run with one wheel lifted goes on with that wheel's load clipped at zero, as the model is
    # written, so it counts; a run that lifts both wheels of one side is one the printed code
    # discards ("Discard result"), and a rise or peak time may never be reached in the window: such
    # a base sample is left out whole, and the report says how many (the indices describe the rest)
    include_status: [ok, wheel_lift]
    drop_incomplete: true
    responses: [y1, y2, y3, y4, y5, y6, y7, y8]
    seed: 2002
