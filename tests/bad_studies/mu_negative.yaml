# expect: mu_negative.yaml:4:41
# expect: friction_mu0: vehicle `medium`: friction_mu0 = -0.5 is outside the allowed range: a finite value > 0
name: x
vehicle: {preset: medium, friction_mu0: -0.5}
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}
