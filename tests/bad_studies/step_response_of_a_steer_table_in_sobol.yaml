# expect: step_response_of_a_steer_table_in_sobol.yaml:12:16
# expect: responses: `y8` (peak_to_steady_yaw_rate) is a step-response datum, written only by a step_steer study, not by this study's maneuver steer_table
name: x
vehicle: medium
maneuver: {kind: steer_table, table: ../steer_tables/ok.csv}
design:
  sobol:
    n: 8
    factors: {m: {span_pct: 10}, iz: {span_pct: 10}}
analysis:
  - kind: sobol
    responses: [max_lateral_accel_mps2, y8]
