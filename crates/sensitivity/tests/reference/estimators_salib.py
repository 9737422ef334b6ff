"""SALib 1.6 reference for crates/sensitivity/tests/estimators_reference.rs.

  estimators_salib.py sobol D N SECOND(0|1) RESAMPLES SEED FUNCTION
  estimators_salib.py morris D R LEVELS RESAMPLES SEED

sobol: SALib's own unscrambled Sobol' sample (SALib.sample.sobol.sample, scramble=False) on the unit box,
FUNCTION evaluated on it (ishigami: a = 7, b = 0.1 on [-pi, pi]^3; gfun: Sobol' g-function with
a = 0, 1, 4.5, 9, 99, ...; constant: 0.1 everywhere; abconst: ishigami with every A and B run set to 1),
then SALib.analyze.sobol.analyze.
morris: SALib.sample.morris.sample on the unit box, the g-function, SALib.analyze.morris.analyze(scaled=False).
Prints one record per line, `KEY v1 v2 ...`, every float as repr (shortest round-trip decimal, exact).
"""

import sys
import warnings

import numpy as np
from SALib.analyze import morris as morris_analyze
from SALib.analyze import sobol as sobol_analyze
from SALib.sample import morris as morris_sample
from SALib.sample import sobol as sobol_sample

warnings.simplefilter("ignore")

G_A = [0.0, 1.0, 4.5, 9.0, 99.0, 99.0, 99.0, 99.0]


def ishigami(u):
    x = -np.pi + 2.0 * np.pi * u
    return np.sin(x[:, 0]) + 7.0 * np.sin(x[:, 1]) ** 2 + 0.1 * x[:, 2] ** 4 * np.sin(x[:, 0])


def gfun(u):
    a = np.array(G_A[: u.shape[1]])
    return np.prod((np.abs(4.0 * u - 2.0) + a) / (1.0 + a), axis=1)


def put(key, values):
    print(key, " ".join(repr(float(v)) for v in values))


def problem(d):
    return {"num_vars": d, "names": [f"x{i}" for i in range(d)], "bounds": [[0.0, 1.0]] * d}


def sobol(d, n, second, resamples, seed, function):
    p = problem(d)
    x = sobol_sample.sample(p, n, calc_second_order=second, scramble=False)
    if function == "ishigami":
        y = ishigami(x)
    elif function == "gfun":
        y = gfun(x)
    elif function == "constant":
        y = np.full(x.shape[0], 0.1)
    elif function == "abconst":
        y = ishigami(x)
        step = 2 * d + 2 if second else d + 2
        y[0::step] = 1.0
        y[step - 1 :: step] = 1.0
    else:
        raise SystemExit(f"unknown function {function}")
    s = sobol_analyze.analyze(p, y, calc_second_order=second, num_resamples=resamples, seed=seed)
    put("Y", y)
    for key in ("S1", "S1_conf", "ST", "ST_conf"):
        put(key, s[key])
    if second:
        for key in ("S2", "S2_conf"):
            put(key, [s[key][j, k] for j in range(d) for k in range(j + 1, d)])


def morris(d, r, levels, resamples, seed):
    p = problem(d)
    x = morris_sample.sample(p, r, num_levels=levels, seed=seed)
    y = gfun(x)
    s = morris_analyze.analyze(p, x, y, num_resamples=resamples, num_levels=levels, scaled=False, seed=seed)
    put("X", x.ravel())
    put("Y", y)
    for key in ("mu", "mu_star", "sigma", "mu_star_conf"):
        put(key, s[key])


if __name__ == "__main__":
    kind, args = sys.argv[1], sys.argv[2:]
    if kind == "sobol":
        sobol(int(args[0]), int(args[1]), args[2] == "1", int(args[3]), int(args[4]), args[5])
    elif kind == "morris":
        morris(int(args[0]), int(args[1]), int(args[2]), int(args[3]), int(args[4]))
    else:
        raise SystemExit(f"unknown kind {kind}")
