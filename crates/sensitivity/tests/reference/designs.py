"""Reference designs for tests/designs_reference.rs, from scipy, SALib and pyDOE3.

Usage: python designs.py COMMAND ARGS... [+ COMMAND ARGS...]...; arrays in (stdin and) stdout are
binary: rows and columns as two little-endian f64, then the values row by row, in command order. Any warning is an error, so a
test also checks that the reference call was made the way the library expects.
"""

import sys
import warnings

import numpy as np
import pyDOE3
from SALib.analyze import morris as morris_analyze
from SALib.sample import sobol as saltelli_sample
from SALib.sample.morris.local import LocalOptimisation
from scipy.stats import qmc

warnings.simplefilter("error")


def write(a):
    a = np.ascontiguousarray(np.atleast_2d(np.asarray(a, dtype="<f8")))
    sys.stdout.buffer.write(np.array(a.shape, dtype="<f8").tobytes())
    sys.stdout.buffer.write(a.tobytes())


def read(stream):
    shape = np.frombuffer(stream.read(16), dtype="<f8").astype(int)
    return np.frombuffer(stream.read(8 * shape[0] * shape[1]), dtype="<f8").reshape(shape)


def unit_problem(d, bounds=None):
    return {"num_vars": d, "names": [f"x{i}" for i in range(d)], "bounds": bounds or [[0.0, 1.0]] * d}


def run(cmd, args):
    if cmd == "sobol":  # n d1 d2 ...: the first n plain points for each dimension
        n = int(args[0])
        for d in map(int, args[1:]):
            write(qmc.Sobol(d, scramble=False).random(n))
    elif cmd == "saltelli":  # (D N second_order(0/1))...: plain Saltelli rows on the unit box each
        for i in range(0, len(args), 3):
            d, n, second = int(args[i]), int(args[i + 1]), args[i + 2] == "1"
            write(saltelli_sample.sample(unit_problem(d), n, calc_second_order=second, scramble=False))
    elif cmd == "morris_analyze":  # levels lo1 hi1 lo2 hi2 ...; stdin X (scaled) and Y (one column)
        levels = int(args[0])
        b = list(map(float, args[1:]))
        bounds = [[b[i], b[i + 1]] for i in range(0, len(b), 2)]
        x, y = read(sys.stdin.buffer), read(sys.stdin.buffer)[:, 0]
        si = morris_analyze.analyze(unit_problem(len(bounds), bounds), x, y, num_levels=levels, seed=1)
        write([si["mu"], si["mu_star"], si["sigma"]])
    elif cmd == "morris_local":  # factors chosen; stdin the candidate pool (M (D+1) rows)
        d, k = int(args[0]), int(args[1])
        pool = read(sys.stdin.buffer).copy()
        m = pool.shape[0] // (d + 1)
        opt = LocalOptimisation()
        write(opt.compute_distance_matrix(pool, m, d, local_optimization=True))
        write(opt.find_local_maximum(pool, m, d, k))
    elif cmd == "lhs":  # points factors seed criterion(none/maximin)
        n, d, seed, crit = int(args[0]), int(args[1]), int(args[2]), args[3]
        write(pyDOE3.lhs(d, samples=n, criterion=None if crit == "none" else crit, seed=seed))
    elif cmd == "ccd":  # factors center0 center1 alpha face
        k, c0, c1, alpha, face = int(args[0]), int(args[1]), int(args[2]), args[3], args[4]
        write(pyDOE3.ccdesign(k, center=(c0, c1), alpha=alpha, face=face))
    elif cmd == "bbd":  # factors center(or "default")
        k = int(args[0])
        write(pyDOE3.bbdesign(k, center=None if args[1] == "default" else int(args[1])))
    else:
        raise SystemExit(f"unknown command {cmd}")


commands = [[]]
for word in sys.argv[1:]:
    if word == "+":
        commands.append([])
    else:
        commands[-1].append(word)
for command in commands:
    run(command[0], command[1:])
