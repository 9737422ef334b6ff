# expect: factorial_b_above_wheelbase.yaml:8:5
# expect: b: vehicle `medium`: the largest cg_to_rear_axle_m (2.6) must stay below the smallest wheelbase_m (2.5)
name: x
vehicle: medium
design:
  full_factorial:
    m: {span_pct: 10, steps: 3}
    b: {levels: [1.6, 2.6]}
    l: {levels: [2.5, 2.75, 3]}
