# expect: duplicate_analysis_name.yaml:10:26
# expect: name: analysis block 2 is named `fit`, as block 1 is
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
analysis:
  - {kind: simple, name: fit}
  - {kind: simple, name: fit, responses: [y1]}
