"""Checks the report's scatter tests with statsmodels and NumPy's own random numbers.

For each Table 5.1 r² cell the report calls "not reproducible from the listing" by scatter, it
re-does the experiment independently: noise of the report's σ on the b-variation runs must bring
the semi-log r² down to the published value on average, and the same noise on the factorial must
give Table 5.2's R² the mean and spread the report prints. Usage: scatter_check.py OUT_DIR
"""
import re
import sys

import numpy as np
import pandas as pd
import statsmodels.api as sm

out = sys.argv[1]
rng = np.random.default_rng(1234)
cmp = pd.read_csv(f"{out}/report/comparison.csv")
cells = cmp[(cmp.source == "Table 5.1") & cmp.explanation.fillna("").str.contains("needs every run to scatter")]
assert len(cells) >= 2, f"expected the scatter tests of y4 and y8, got {len(cells)}"

oat = pd.read_parquet(f"{out}/oat/runs")
oat = oat[oat.vehicle == "medium"]
nominal = oat[oat.varied_parameter.isna()].iloc[0]
fac = pd.read_parquet(f"{out}/factorial/runs")
X = sm.add_constant(fac[["mass_kg", "yaw_inertia_kgm2", "stability_factor", "rear_roll_stiffness_coeff"]].to_numpy())
labels = {"b": "cg_to_rear_axle_m", "m": "mass_kg", "Iz": "yaw_inertia_kgm2", "krs": "rear_roll_stiffness_coeff"}

for _, c in cells.iterrows():
    text = c.explanation
    sigma = float(re.search(r"σ = ([0-9.]+) %", text).group(1)) / 100
    mean, sd = (float(v) for v in re.search(r"would be ([0-9.]+) ± ([0-9.e-]+)", text).groups())
    param = labels[c["item"].split(" ", 1)[1]]
    rows = oat[oat.varied_parameter.isna() | (oat.varied_parameter == param)]
    x = rows.variation_pct.to_numpy()
    v = rows[c.response].to_numpy()
    semi_log = param == "cg_to_rear_axle_m"
    r2 = []
    for _ in range(4000):
        y = 100 * v * (1 + sigma * rng.standard_normal(len(v))) / nominal[c.response]
        r2.append(sm.OLS(np.log(y) if semi_log else y, sm.add_constant(x)).fit().rsquared)
    oat_mean = float(np.mean(r2))
    assert abs(oat_mean - c.published) < 0.03, f"{c.response} {c['item']}: mean r² {oat_mean} vs {c.published}"

    y = fac[c.response].to_numpy()
    draws = [sm.OLS(y * (1 + sigma * rng.standard_normal(len(y))), X).fit().rsquared for _ in range(300)]
    py_mean, py_sd = float(np.mean(draws)), float(np.std(draws, ddof=1))
    assert abs(py_mean - mean) < 4 * sd / np.sqrt(300) + 1e-3, f"{c.response}: R² {py_mean} vs report {mean}"
    assert 0.75 < py_sd / sd < 1.33, f"{c.response}: sd {py_sd} vs report {sd}"
    print(f"{c.response} {c['item']}: sigma {sigma:.4f} oat r2 {oat_mean:.4f} (published {c.published}); "
          f"factorial R2 {py_mean:.4f} ± {py_sd:.4f} (report {mean} ± {sd})")
