# expect: driver_preview_zero.yaml:5:62
# expect: driver_preview_s = 0 is outside the allowed range: a finite value > 0 s
name: x
vehicle: medium
maneuver: {kind: iso3888_1, speed_mps: 15, driver_preview_s: 0}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
