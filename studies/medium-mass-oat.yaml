# One-at-a-time variation of b and m for the medium car (Figures 5.x style).
name: medium-mass-oat
vehicle: medium
model: {formulation: thesis, tire: piecewise, integrator: thesis, metrics: thesis}
maneuver: {speed_mps: 20, steer_deg: 2, duration_s: 10, step_s: 0.00125}
design:
  one_at_a_time:
    b: {span_pct: 15, steps: 11}
    m: {span_pct: 50, steps: 11}
analysis:
  - kind: simple
    semi_log: [b]
