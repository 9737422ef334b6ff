# expect: evidence_without_an_evidence_formulation.yaml:6:11
# expect: evidence: `evidence: true` is for a study of an evidence-only formulation (thesis_b_rear_sign_flipped); this study's is thesis
name: x
vehicle: medium
model: {formulation: thesis, integrator: thesis}
evidence: true
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
