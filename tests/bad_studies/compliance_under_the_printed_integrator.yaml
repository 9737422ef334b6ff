# expect: steering_compliance_deg_per_kn
# expect: needs formulation corrected with integrator rk4
# expect: the printed code has a rigid steering system
name: x
vehicle: ../bad_vehicles/compliant.yaml
model: {formulation: thesis, integrator: thesis, metrics: thesis}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
