# expect: sampled_duration_not_multiple_of_step.yaml:8:15
# expect: duration_s: vehicle `medium`, lower end of the range: duration_s = 1.0001 must be a whole number
name: x
vehicle: medium
design:
  sobol:
    n: 8
    factors: {duration_s: {min: 1.0001, max: 1.5001}, m: {span_pct: 10}}
