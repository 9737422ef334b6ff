"""Reads a latdyn output folder's fits/derivatives.parquet with pandas and DuckDB as a user
would, and checks its columns, its size and that each elasticity is derivative·p/y of the runs
table's p and y. Usage: read_derivatives.py DIR N_ROWS."""
import sys

import duckdb
import pandas as pd

out, n_rows = sys.argv[1], int(sys.argv[2])
path = f"{out}/fits/derivatives.parquet"
con = duckdb.connect()
cols = dict(con.sql(f"select column_name, column_type from (describe select * from read_parquet('{path}'))").fetchall())
expect = {"analysis": "VARCHAR", "run_id": "BIGINT", "vehicle": "VARCHAR", "response": "VARCHAR",
          "parameter": "VARCHAR", "value": "DOUBLE", "derivative": "DOUBLE", "elasticity": "DOUBLE"}
assert cols == expect, cols
((count,),) = con.sql(f"select count(*) from read_parquet('{path}')").fetchall()
assert count == n_rows, (count, n_rows)

d = pd.read_parquet(path)
runs = pd.read_parquet(f"{out}/runs")
checked = 0
for _, row in d.iterrows():
    run = runs[runs["run_id"] == row["run_id"]].iloc[0]
    y = run[row["response"]]
    assert abs(row["value"] - y) <= 1e-12 * abs(y), (row["response"], row["value"], y)
    e = row["derivative"] * run[row["parameter"]] / row["value"]
    assert abs(row["elasticity"] - e) <= 1e-12 * abs(e), (row["elasticity"], e)
    checked += 1
# the steady yaw rate falls as the mass grows (the medium car understeers)
m = d[(d.response == "steady_yaw_rate_radps") & (d.parameter == "mass_kg")]
assert (m.derivative < 0).all(), m
print("ok", checked)
