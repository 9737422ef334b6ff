# a valid vehicle with a compliant steering system (tests/bad_studies/compliance_under_the_printed_integrator.yaml)
name: compliant
preset: medium
steering_compliance_deg_per_kn: 0.3
