# expect: unknown_analysis_kind.yaml:9:11
# expect: kind: `simpel` is not one of simple, multiple, quadratic, sobol, morris, frequency_response, derivatives (did you mean `simple`?)
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}
analysis:
  - kind: simpel
