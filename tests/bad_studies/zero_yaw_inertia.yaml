# expect: zero_yaw_inertia.yaml:4:45
# expect: yaw_inertia_kgm2: vehicle `medium`: yaw_inertia_kgm2 = 0 is outside the allowed range: a finite value > 0 kg·m²
name: x
vehicle: {preset: medium, yaw_inertia_kgm2: 0}
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}
