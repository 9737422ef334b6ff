# expect: evidence_formulation_without_evidence.yaml:6:22
# expect: formulation: `thesis_b_rear_sign_flipped` is not a model to choose
# expect: add `evidence: true`
name: x
vehicle: medium
model: {formulation: thesis_b_rear_sign_flipped, integrator: thesis}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
