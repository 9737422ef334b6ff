# expect: morris_odd_levels.yaml:8:13: levels
# expect: must be even
name: t
vehicle: medium
design:
  morris:
    trajectories: 10
    levels: 5
    factors:
      m: {span_pct: 50}
      iz: {span_pct: 50}
