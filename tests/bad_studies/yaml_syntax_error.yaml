# expect: yaml_syntax_error.yaml:7:8
# expect: m: unclosed bracket '{'
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11
