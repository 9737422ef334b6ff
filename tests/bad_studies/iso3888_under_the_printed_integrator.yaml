# expect: iso3888_under_the_printed_integrator.yaml:6:8
# expect: integrator
# expect: the closed loop iso3888_1 needs integrator rk4
name: x
vehicle: medium
model: {formulation: thesis, integrator: thesis, metrics: thesis}
maneuver: {kind: iso3888_1}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
