# expect: steer_table_non_monotonic.yaml:5:38
# expect: row 3: t_s = 0.5 does not increase
name: x
vehicle: medium
maneuver: {kind: steer_table, table: ../steer_tables/non_monotonic.csv}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
