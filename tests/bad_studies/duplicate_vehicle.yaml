# expect: duplicate_vehicle.yaml:4:19
# expect: vehicle: vehicle `medium` is listed twice; give one a `name`
name: x
vehicle: [medium, medium]
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}
