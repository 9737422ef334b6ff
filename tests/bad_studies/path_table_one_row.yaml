# expect: path_table_one_row.yaml:6:41
# expect: path table
# expect: a path table needs at least two rows of (x_m, y_m)
name: x
vehicle: medium
maneuver: {kind: path_following, table: ../paths/one_row.csv}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
