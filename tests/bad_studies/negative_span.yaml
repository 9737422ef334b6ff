# expect: negative_span.yaml:7:19
# expect: span_pct: span_pct = -10 must be at least 0 and below 100 (%)
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: -10, steps: 5}
