# expect: duration_axis_not_multiple_of_step.yaml:7:17
# expect: duration_s: vehicle `medium`, level 1: duration_s = 1.0001 must be a whole number (1 to 100000000) of step_s = 0.00125
name: x
vehicle: medium
design:
  one_at_a_time:
    duration_s: {levels: [1.0001]}
