# expect: cornering_stiffness_n_per_rad
# expect: varying cornering_stiffness_n_per_rad changes nothing
name: x
vehicle: {preset: medium, c_alpha_f: 45000, c_alpha_r: 60000}
design:
  one_at_a_time:
    c_alpha: {span_pct: 10, steps: 3}
