# expect: empty_design.yaml
# expect: design: name at least one parameter to vary
name: x
vehicle: medium
design:
  one_at_a_time: {}
