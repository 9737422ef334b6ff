"""Reads a latdyn output folder with pyarrow, pandas and DuckDB as a user would, and checks the
runs table's columns, types, metadata and a few values. Usage: read_runs.py DIR N_RUNS."""
import json
import sys

import duckdb
import pandas as pd
import pyarrow.parquet as pq

out, n_runs = sys.argv[1], int(sys.argv[2])
files = f"{out}/runs/*.parquet"
con = duckdb.connect()

cols = dict(con.sql(f"select column_name, column_type from (describe select * from read_parquet('{files}'))").fetchall())
expect = {"run_id": "BIGINT", "study": "VARCHAR", "vehicle": "VARCHAR", "varied_parameter": "VARCHAR",
          "variation_pct": "DOUBLE", "status": "VARCHAR", "formulation": "VARCHAR", "tire": "VARCHAR",
          "integrator": "VARCHAR", "metrics": "VARCHAR"}
params = ["wheelbase_m", "cg_to_rear_axle_m", "mass_kg", "yaw_inertia_kgm2", "stability_factor",
          "rear_roll_stiffness_coeff", "cg_height_m", "cornering_stiffness_n_per_rad", "friction_mu0",
          "friction_load_slope", "speed_mps", "steer_deg", "duration_s", "step_s"]
responses = ["steady_vy_mps", "steady_yaw_rate_radps", "rise_time_vy_s", "rise_time_yaw_rate_s",
             "peak_time_vy_s", "peak_time_yaw_rate_s", "peak_to_steady_vy", "peak_to_steady_yaw_rate",
             "overshoot_vy_pct", "overshoot_yaw_rate_pct"]
expect.update({p: "DOUBLE" for p in params + responses})
expect.update({f"{p}_level": "INTEGER" for p in ["mass_kg", "yaw_inertia_kgm2", "stability_factor", "rear_roll_stiffness_coeff"]})
for name, typ in expect.items():
    assert cols.get(name) == typ, f"{name}: DuckDB sees {cols.get(name)}, expected {typ}"

meta = {k.decode(): v.decode() for k, v in con.sql(f"select key, value from parquet_kv_metadata('{files}')").fetchall()}
for key in ["latdyn.version", "latdyn.study_sha256", "latdyn.study_yaml"]:
    assert key in meta, f"missing key-value metadata {key}: {sorted(meta)}"
assert len(meta["latdyn.study_sha256"]) == 64
assert "full_factorial" in meta["latdyn.study_yaml"]
manifest = json.load(open(f"{out}/manifest.json"))
assert manifest["study_sha256"] == meta["latdyn.study_sha256"]

count, lo, hi, distinct = con.sql(f"select count(*), min(run_id), max(run_id), count(distinct run_id) from read_parquet('{files}')").fetchall()[0]
assert (count, lo, hi, distinct) == (n_runs, 0, n_runs - 1, n_runs), (count, lo, hi, distinct)

# the centre of the 7^4 grid is the nominal medium car
centre = con.sql(f"""select steady_vy_mps, steady_yaw_rate_radps, status from read_parquet('{files}')
                     where mass_kg = 1500 and yaw_inertia_kgm2 = 2200 and stability_factor = 1.41
                     and rear_roll_stiffness_coeff = 1""").fetchall()
assert len(centre) == 1 and abs(centre[0][0] - -0.479171894084) < 1e-11 and centre[0][2] == "ok", centre

df = pd.read_parquet(f"{out}/runs")
assert len(df) == n_runs
assert str(df["run_id"].dtype) == "int64" and str(df["mass_kg_level"].dtype) == "int32"
assert df["varied_parameter"].isna().all(), "a factorial has no one-at-a-time parameter"
assert df.sort_values("run_id")["rear_roll_stiffness_coeff_level"].head(8).tolist() == [0, 1, 2, 3, 4, 5, 6, 0]
schema = pq.read_schema(pq.ParquetDataset(f"{out}/runs").files[0])
assert schema.field("steady_vy_mps").nullable and not schema.field("mass_kg").nullable
print("ok", count)
