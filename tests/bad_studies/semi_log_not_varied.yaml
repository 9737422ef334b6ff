# expect: semi_log_not_varied.yaml:10:15
# expect: semi_log: `yaw_inertia_kgm2` is not varied in this design (varied: mass_kg)
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}
analysis:
  - kind: simple
    semi_log: [iz]
