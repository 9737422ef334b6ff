# expect: path_table_x_not_increasing.yaml:5:41
# expect: row 3: x_m = 15 does not increase (previous row 20)
name: x
vehicle: medium
maneuver: {kind: path_following, table: ../paths/x_back.csv}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
