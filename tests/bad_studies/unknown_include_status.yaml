# expect: unknown_include_status.yaml:10:21
# expect: include_status: `crashed` is not one of ok, wheel_lift, two_wheel_lift, beyond_limit, not_converged, non_finite (did you mean `ok`?)
name: x
vehicle: medium
design:
  one_at_a_time:
    m: {span_pct: 50, steps: 11}
analysis:
  - kind: simple
    include_status: [ok, crashed]
