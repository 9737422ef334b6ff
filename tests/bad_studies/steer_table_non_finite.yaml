# expect: steer_table_non_finite.yaml:5:38
# expect: row 2: t_s = 1, steer_deg = NaN must both be finite
name: x
vehicle: medium
maneuver: {kind: steer_table, table: ../steer_tables/non_finite.csv}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
