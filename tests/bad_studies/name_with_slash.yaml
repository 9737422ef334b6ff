# expect: name_with_slash.yaml:3:7
# expect: name: `../x` must be a non-empty name of letters, digits, '-', '_' or '.' (it names the output folder)
name: ../x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}
