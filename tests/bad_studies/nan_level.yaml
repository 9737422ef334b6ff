# expect: nan_level.yaml:7:17
# expect: m: `levels` must be a non-empty list of finite numbers
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {levels: [1000, .nan]}
