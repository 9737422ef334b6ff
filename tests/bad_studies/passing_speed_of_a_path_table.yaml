# expect: passing_speed_of_a_path_table.yaml:5:82
# expect: `passing_speed_from_mps` belongs to kinds iso3888_1 and iso3888_2, not path_following
name: x
vehicle: medium
maneuver: {kind: path_following, table: ../paths/ok.csv, passing_speed_from_mps: 5, passing_speed_to_mps: 30}
design:
  one_at_a_time:
    m: {span_pct: 10, steps: 3}
