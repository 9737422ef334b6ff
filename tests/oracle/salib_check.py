"""Referee for latdyn's sensitivity indices: runs SALib 1.6's analyzers on a latdyn output
folder's runs (read with pandas, in run_id order) and compares with fits/sensitivity.parquet.

usage: salib_check.py OUT_DIR sobol|morris SECOND_ORDER(0|1) LEVELS RESAMPLES FACTOR...

Prints one line per compared index; exits 1 on any estimate off by more than 1e-10
(relative to max(1, |SALib|)) or any confidence half-width outside [0.8, 1.25] x SALib's
(with 1,000 resamples each, either bootstrap's sd is itself known to about 2 %).
"""
import glob
import sys

import numpy as np
import pandas as pd
from SALib.analyze import morris as morris_analyze
from SALib.analyze import sobol as sobol_analyze

out, method, second_order, levels, resamples = sys.argv[1], sys.argv[2], sys.argv[3] == "1", int(sys.argv[4]), int(sys.argv[5])
factors = sys.argv[6:]
runs = pd.concat([pd.read_parquet(f) for f in sorted(glob.glob(f"{out}/runs/**/*.parquet", recursive=True))])
runs = runs.sort_values("run_id").reset_index(drop=True)
ours = pd.read_parquet(f"{out}/fits/sensitivity.parquet")
ours = ours[ours["vehicle"] == runs["vehicle"].iloc[0]]
X = runs[factors].to_numpy()
problem = {
    "num_vars": len(factors),
    "names": factors,
    "bounds": [[float(X[:, j].min()), float(X[:, j].max())] for j in range(len(factors))],
}
bad = 0
compared = 0
widths = []


def check(response, index, factor, factor_2, ref, ref_conf):
    global bad, compared
    sel = (ours["response"] == response) & (ours["index"] == index) & (ours["factor"] == factor)
    if factor_2 is None:
        sel &= ours["factor_2"].isna()
    else:
        sel &= ours["factor_2"] == factor_2
    row = ours[sel]
    if len(row) != 1:
        print(f"MISSING {response} {index} {factor} {factor_2}")
        bad += 1
        return
    est = float(row["estimate"].iloc[0])
    diff = abs(est - ref)
    ok = diff <= 1e-10 * max(1.0, abs(ref))
    compared += 1
    if ref_conf is not None and ref_conf > 0:
        half = (float(row["ci_high"].iloc[0]) - float(row["ci_low"].iloc[0])) / 2
        widths.append(half / ref_conf)
    if not ok:
        bad += 1
    print(f"{'ok ' if ok else 'BAD'} {response} {index} {factor} {factor_2 or ''} latdyn {est!r} SALib {ref!r} diff {diff:.3e}")


for response in sorted(set(ours["response"])):
    Y = runs[response].to_numpy(dtype=float)
    if method == "sobol":
        S = sobol_analyze.analyze(problem, Y, calc_second_order=second_order, num_resamples=resamples, seed=1)
        for j, f in enumerate(factors):
            check(response, "S1", f, None, float(S["S1"][j]), float(S["S1_conf"][j]))
            check(response, "ST", f, None, float(S["ST"][j]), float(S["ST_conf"][j]))
            if second_order:
                for k in range(j + 1, len(factors)):
                    check(response, "S2", f, factors[k], float(S["S2"][j, k]), float(S["S2_conf"][j, k]))
    else:
        S = morris_analyze.analyze(problem, X, Y, num_resamples=resamples, num_levels=levels, seed=1)
        for j, f in enumerate(factors):
            check(response, "mu", f, None, float(S["mu"][j]), None)
            check(response, "mu_star", f, None, float(S["mu_star"][j]), float(S["mu_star_conf"][j]))
            check(response, "sigma", f, None, float(S["sigma"][j]), None)

ratio = np.array(widths)
print(f"compared {compared} indices; confidence half-width / SALib's: min {ratio.min():.3f} median {np.median(ratio):.3f} max {ratio.max():.3f}")
if ratio.min() < 0.8 or ratio.max() > 1.25:
    print("BAD confidence widths outside [0.8, 1.25] of SALib's")
    bad += 1
sys.exit(1 if bad else 0)
