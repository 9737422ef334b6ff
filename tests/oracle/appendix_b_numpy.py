#!/usr/bin/env python3
"""NumPy port of `appendix_b.py` (the literal Appendix B transcription), advancing many runs at once.

Every state variable and every parameter is an array of shape (runs,); one Python loop walks the
time steps, and each step is some 250 whole-array operations. The arithmetic is the scalar
oracle's, operation for operation and in the same order (IEEE doubles, left to right as MATLAB
evaluates the printed lines), so the results are bit-identical to `appendix_b.py`, not merely
close. Only parameter-only subexpressions are hoisted out of the time loop, and only where they
are a complete operand of the printed expression (e.g. `m*b*hh` in `m*b*hh*X/((a+b)*c)`), which
does not change any rounding.

What differs from the scalar code, without changing values:
  * the piecewise tire's if/elseif chain finds its segment by counting breakpoints (the first
    with x <= p, as the chain tests), then applies that segment's printed expression from a table
    of slopes and offsets, at |a| with a's sign copied back (checked value for value against the
    chain, breakpoints, their neighbours, +-0, +-inf and NaN included);
  * the four wheels' loads, slips and forces are rows of (4, runs) arrays;
  * `if`s on one run's values (wheel lift, the |A| < 1e-5 branch of the quadratic, disc >= 0)
    become `np.where` in the scalar code's order, skipped when no run takes the branch
    (np.sqrt of a negative discriminant gives the scalar code's NaN by itself);
  * where Python would raise (ZeroDivisionError, math.sqrt of a negative), which the scalar
    oracle reports as "no result", the run is flagged instead and reported as None;
  * only the first 2.5 s (the response window) of each trajectory is kept, together with running
    min/max/finiteness over the whole run, which is all the response data need.

Scope: the piecewise tire (the dissertation's), every formulation ("thesis", "corrected",
"thesis_b_rear_sign_flipped"). Runs simulated together must share duration and step (one N).

Usage:
  appendix_b_numpy.py [--status] < runs.json > responses.json
                          same JSON interface as appendix_b.py (--status: add latdyn's run status)
  appendix_b_numpy.py --compare [N [G]]
                          agreement with appendix_b.py on N varied runs (30) and G runs of the
                          2,401-run factorial (10)
"""
import json
import math
import os
import sys

import numpy as np

p01 = 0.1; p02 = 0.20; p03 = 0.31; p04 = 0.42; p05 = 0.545; p06 = 0.681; p07 = 0.85
p08 = 1.06; p09 = 1.38; p1 = 2.0; pc = 3.0; p2 = 8.7
q1 = 0.1; q2 = 0.2; q3 = 0.3; q4 = 0.4; q5 = 0.5; q6 = 0.6; q7 = 0.7; q8 = 0.8; q9 = 0.9; qp2 = 0.9

# The chain's breakpoints in the order it tests them; segment k is the first with x <= _P[k]
# (k = 12: beyond p2). Segment k's value is _SL[k] * (x - _X0[k]) + _Y0[k], the printed
# expression with the same constants (slopes computed exactly as the listing writes them). The
# constant segments are 0 * (x - 0) + 1.0 and 0 * (x - 0) + qp2, exact for finite x; the first
# is (q1/p01) * (x - 0.0) + 0.0, exact for x >= +0.
_P = np.array([p01, p02, p03, p04, p05, p06, p07, p08, p09, p1, pc, p2])
_P3 = _P[:, None, None]
_SL = np.array([q1 / p01, (q2 - q1) / (p02 - p01), (q3 - q2) / (p03 - p02), (q4 - q3) / (p04 - p03),
                (q5 - q4) / (p05 - p04), (q6 - q5) / (p06 - p05), (q7 - q6) / (p07 - p06),
                (q8 - q7) / (p08 - p07), (q9 - q8) / (p09 - p08), (1 - q9) / (p1 - p09), 0.0,
                (qp2 - 1) / (p2 - pc), 0.0])
_X0 = np.array([0.0, p01, p02, p03, p04, p05, p06, p07, p08, p09, 0.0, pc, 0.0])
_Y0 = np.array([0.0, q1, q2, q3, q4, q5, q6, q7, q8, q9, 1.0, 1, qp2])

# The three nominal parameter sets of §4.3 (crates/model/src/params.rs, Preset::params).
PRESETS = {name: dict(wheelbase_m=l, cg_to_rear_axle_m=b, mass_kg=m, yaw_inertia_kgm2=iz,
                      stability_factor=sf, rear_roll_stiffness_coeff=1.0, cg_height_m=0.5,
                      cornering_stiffness_n_per_rad=50_000.0, friction_mu0=0.95,
                      friction_load_slope=0.2, speed_mps=20.0, steer_deg=2.0, duration_s=10.0,
                      step_s=1.25e-3)
           for name, (l, b, m, iz, sf) in {"small": (2.6, 1.6, 1000.0, 1400.0, 1.5),
                                           "medium": (2.75, 1.65, 1500.0, 2200.0, 1.41),
                                           "suv": (3.0, 1.8, 2000.0, 2800.0, 1.125)}.items()}

RESPONSES = ["steady_vy_mps", "steady_yaw_rate_radps", "rise_time_vy_s", "rise_time_yaw_rate_s",
             "peak_time_vy_s", "peak_time_yaw_rate_s", "peak_to_steady_vy", "peak_to_steady_yaw_rate"]


def piecewise(a_1):
    """The printed if/elseif chain on a 2-D array (4 wheels x runs), value for value: for a_1 < 0
    the chain evaluates the positive branch's expression at |a_1| and negates it, and so does this
    (the sign is copied from a_1 at the end; -0.0 and +0.0 come out as in the chain)."""
    x = np.abs(a_1)
    # first segment with x <= p: 12 - #(x <= p); NaN compares false everywhere: segment 12,
    # like the chain's final else
    k = (12 - (x <= _P3).view(np.uint8).sum(axis=0, dtype=np.uint8)).astype(np.intp)
    xc = np.fmin(x, 9.0)                            # beyond p2 (also inf, NaN): 0 * 9 + qp2
    v = _SL[k] * (xc - _X0[k]) + _Y0[k]
    # the sign of a_1, but + for NaN (the chain's a_1 < 0 is false for NaN)
    return np.copysign(v, np.fmin(a_1, 1.0))


def _col(params, key, n):
    v = np.asarray(params[key], dtype=np.float64)
    return np.broadcast_to(v, (n,)).copy() if v.shape != (n,) else v.copy()


def simulate_batch(params, formulation="thesis", tire="piecewise"):
    """params: canonical name -> scalar or array of shape (runs,). Returns (responses, ok, status):
    a dict of response name -> float array (NaN where the scalar oracle gives None); a bool array,
    False where the scalar oracle returns None for the whole run; and latdyn's run status, which
    the scalar oracle does not report: {"status": "ok" | "wheel_lift" | "two_wheel_lift" |
    "non_finite" per run, "status_time_s": start of the first step (0-based step index * h) with
    that condition, NaN for "ok"}. A wheel is lifted when its clamped load is 0 (before its
    partner takes the axle load); two-wheel lift is both wheels of one side (1 & 4 or 2 & 3).
    "non_finite": some step raised in the scalar code or gave NaN/inf (no result). A run whose
    steps are all fine but whose steady values are 0 (zero steer: the scalar code's PER divides
    by 0) has no result either (ok False) but keeps its lift status."""
    if tire != "piecewise":
        raise ValueError("the NumPy port implements the piecewise tire only")
    if formulation not in ("thesis", "corrected", "thesis_b_rear_sign_flipped"):
        raise ValueError(f"unknown formulation {formulation!r}")
    n = max(np.size(v) for v in params.values())
    P = {k: _col(params, k, n) for k in params}
    durations, steps = np.unique(P["duration_s"]), np.unique(P["step_s"])
    if len(durations) != 1 or len(steps) != 1:
        raise ValueError("runs simulated together must share duration_s and step_s")
    g = 9.81
    m = P["mass_kg"]; V = P["speed_mps"]; Delta = P["steer_deg"]
    t = float(durations[0]); N = round(t / float(steps[0])); h = t / N
    b = P["cg_to_rear_axle_m"]; a = P["wheelbase_m"] - b
    hh = P["cg_height_m"]; c = 2 * P["stability_factor"] * hh
    krs = P["rear_roll_stiffness_coeff"]; mu = P["friction_mu0"]; su = P["friction_load_slope"]
    Iz = P["yaw_inertia_kgm2"]; Calpha = P["cornering_stiffness_n_per_rad"]
    flipped_rear = formulation == "thesis_b_rear_sign_flipped"
    corrected = formulation == "corrected"

    # Parameter-only operands of the printed expressions (each exactly as the listing groups it).
    VV = V * V
    Bs = Delta * math.pi / 180
    W12 = m * b * g / ((a + b) * 2); K12 = m * b * hh; Dz = (a + b) * c
    W34 = m * a * g / ((a + b) * 2); K34 = m * a * hh * krs
    L12 = m * b * g / ((a + b)); L34 = m * a * g / ((a + b))
    W4 = np.stack((W12, W12, W34, W34)); K4 = np.stack((K12, K12, K34, K34))
    SG4 = np.array([[1.0], [-1.0], [-1.0], [1.0]])
    SU = su / (m * g)
    CA1 = su * (b * b) * (hh * hh) / ((c * c) * g * ((a + b) * (a + b)))
    CA2 = su * (a * a) * (hh * hh) * (krs * krs) / ((c * c) * g * ((a + b) * (a + b)))
    CP = (mu * b * hh / (c * (a + b))) - (su * (b * b) * hh / (c * ((a + b) * (a + b))))
    CQ = (mu * a * hh * krs / (c * (a + b))) - (su * (a * a) * hh * krs / (c * ((a + b) * (a + b))))
    CC1 = ((su / 4) * g * (b * b) / ((a + b) * (a + b))) - ((mu / 2) * g * b / (a + b))
    CC2 = ((su / 4) * g * (a * a) / ((a + b) * (a + b))) - ((mu / 2) * g * a / (a + b))
    MAB = m * a * b / ((a + b) * Iz)
    T0b = (mu / 2) * g - ((su / 4) * g * b / (a + b)); SB = su * b * (hh * hh); DB = (c * c) * g * (a + b)
    KB = (-mu + (su * b / (a + b)))
    T0a = (mu / 2) * g - ((su / 4) * g * a / (a + b)); SA = su * a * (hh * hh) * (krs * krs)
    DA = (c * c) * g * (a + b); HK = hh * krs; KA = (mu - (su * a / (a + b)))
    h2 = h / 2

    window = min(round(2.5 / h) + 1, N + 1)
    W1 = np.empty((window, n)); W2 = np.empty((window, n))   # yb1, yb2 over the window
    Y0 = np.zeros(n); Y1 = np.zeros(n); Yp0 = None
    W1[0] = Y0; W2[0] = Y1
    min1 = Y0.copy(); max2 = Y1.copy(); maxabs2 = np.abs(Y1)
    finite = np.ones(n, dtype=bool); fail = np.zeros(n, dtype=bool)
    wheel = np.zeros(n, dtype=bool); two = np.zeros(n, dtype=bool)     # latdyn's RunStatus flags
    first_lift = np.full(n, -1); first_two = np.full(n, -1); first_fail = np.full(n, -1)
    ss1 = ss2 = None

    with np.errstate(all="ignore"):
        for ii in range(1, N + 1):
            Vx2 = VV - (Y0 * Y0)
            fail |= Vx2 < 0                                  # math.sqrt raises
            Vx = np.sqrt(Vx2)
            fail |= Vx == 0                                  # .../Vx raises
            dVy = 0.0 if ii == 1 else ((Y0 - Yp0) / h)
            X = dVy + Vx * Y1
            # Fz1..Fz4 as rows: W +/- m*b*hh*X/((a+b)*c) (x - y is x + (-y) exactly), clamped at 0
            Fz = W4 + SG4 * (K4 * X / Dz)
            Fz = np.where(Fz < 0, 0.0, Fz)
            z = Fz == 0                                      # clamped: lifted
            if z.any():
                z1, z2, z3, z4 = z
                now = z1 | z2 | z3 | z4
                first_lift = np.where(now & ~wheel, ii - 1, first_lift); wheel |= now
                now = (z1 & z4) | (z2 & z3)
                first_two = np.where(now & ~two, ii - 1, first_two); two |= now
                # the code's four if-blocks, in order: a lifted wheel's partner carries the axle
                Fz[1] = np.where(Fz[0] == 0, L12, Fz[1])
                Fz[0] = np.where(Fz[1] == 0, L12, Fz[0])
                Fz[3] = np.where(Fz[2] == 0, L34, Fz[3])
                Fz[2] = np.where(Fz[3] == 0, L34, Fz[2])
                lift = Fz == 0
            else:
                lift = None
            uF = (mu - SU * Fz) * Fz                         # u_i * Fz_i
            if (uF == 0).any():                              # Calpha/(u*Fz) raises (loaded wheel)
                fail |= ((uF == 0) if lift is None else (~lift & (uF == 0))).any(axis=0)
            front = ((-Y0 - a * Y1) / Vx) + Bs
            rear = (-Y0 + b * Y1) / Vx
            slip = ((Calpha / uF).reshape(2, 2, n) * np.stack((front, rear))[:, None, :]).reshape(4, n)
            F = piecewise(slip if lift is None else np.where(lift, 0.0, slip))
            f1, f2, f3, f4 = F
            s12 = f1 + f2; s34 = f3 + f4; d21 = f2 - f1; d43 = f4 - f3
            A = CA1 * s12 + CA2 * s34
            Bq = 1 - (CP * (f1 - f2) - CQ * (d43 if flipped_rear else (f3 - f4)))
            C_ = CC1 * s12 + CC2 * s34
            Bq1 = Bq if corrected else (Bq + 1)
            A2Vx = 2 * A * Vx; AVV = A * (Vx * Vx); A4 = 4 * A; A2 = 2 * A
            small = np.abs(A) < 0.00001
            any_small = small.any()

            def rates(w):
                """(dV(w), DN_EN(w)) of the scalar code; Vx*w is shared by both."""
                nonlocal fail
                Vw = Vx * w
                Xw = dVy + Vw
                XX = Xw * Xw
                DN = MAB * ((T0b - (SB * XX / DB)) * s12 + (hh * Xw / c) * KB * d21)
                EN = MAB * ((T0a - (SA * XX / DA)) * s34 + (HK * Xw / c) * KA * d43)
                BN = A2Vx * w + Bq
                CN = C_ + AVV * (w * w) + Vw * Bq1
                disc = (BN * BN) - A4 * CN
                # disc < 0: the scalar code's NaN, which np.sqrt gives too
                dv = (-BN + np.sqrt(disc)) / A2
                if any_small:
                    fail |= small & (BN == 0)                # (-CN)/BN raises
                    dv = np.where(small, (-CN) / BN, dv)
                return dv, DN - EN

            d, e = rates(Y1); k10 = Y0 + h2 * d; k11 = Y1 + h2 * e
            d, e = rates(k11); k20 = Y0 + h2 * d; k21 = Y1 + h2 * e
            d, e = rates(k21); k30 = Y0 + h * d; k31 = Y1 + h * e
            d, e = rates(k31); k40 = Y0 + h * d; k41 = Y1 + h * e
            t0 = (1 / 3) * Y0; t1 = (1 / 3) * Y1
            n0 = (Y0 + (1 / 3) * k10 - t0 + (2 / 3) * k20 - (2 / 3) * Y0 + (1 / 3) * k30
                  - t0 + (1 / 6) * k40 - (1 / 6) * Y0)
            n1 = (Y1 + (1 / 3) * k11 - t1 + (2 / 3) * k21 - (2 / 3) * Y1 + (1 / 3) * k31
                  - t1 + (1 / 6) * k41 - (1 / 6) * Y1)
            Yp0, Y0, Y1 = Y0, n0, n1
            if ii < window:
                W1[ii] = Y0; W2[ii] = Y1
            if ii == N - 1:
                ss1 = Y0; ss2 = Y1
            finite &= np.isfinite(Y0) & np.isfinite(Y1)
            first_fail = np.where((fail | ~finite) & (first_fail < 0), ii - 1, first_fail)
            np.fmin(min1, Y0, out=min1); np.fmax(max2, Y1, out=max2)
            np.fmax(maxabs2, np.abs(Y1), out=maxabs2)
        if N == 1:
            ss1 = np.zeros(n); ss2 = np.zeros(n)

        fail |= ~finite
        stepped = ~fail                                      # every step computed, all finite
        fail |= (ss1 == 0) | (ss2 == 0)                      # PER's x/0 raises
        iih = np.arange(1, window + 1)[:, None] * h         # ii*h, ii = 1..window

        def first(cond):
            """min(ii*h if cond else 100) over the window, as NaN for 100 (None)."""
            hit = cond.any(axis=0)
            return np.where(hit, iih[cond.argmax(axis=0), 0], np.nan)

        RT1 = first(W1 < 0.9 * ss1)
        RT2 = first(np.abs(W2) > 0.9 * np.abs(ss2))
        amin1 = np.abs(min1); amax2 = np.abs(max2)
        OS1 = np.where(amin1 > np.abs(ss1), first(np.abs(W1) == amin1), np.nan)
        OS2 = np.where(amax2 > np.abs(ss2), first(np.abs(W2) == amax2), np.nan)
        PER1 = (amin1 * 180 / math.pi) / (np.abs(ss1) * 180 / math.pi)
        PER2 = (maxabs2 * 180 / math.pi) / (np.abs(ss2) * 180 / math.pi)
    ok = ~fail
    out = dict(zip(RESPONSES, (ss1, ss2, RT1, RT2, OS1, OS2, PER1, PER2)))
    status = np.where(~stepped, "non_finite", np.where(two, "two_wheel_lift", np.where(wheel, "wheel_lift", "ok")))
    step = np.where(~stepped, first_fail, np.where(two, first_two, np.where(wheel, first_lift, -1)))
    status_time = np.where(step >= 0, step * h, np.nan)
    return {k: np.where(ok, v, np.nan) for k, v in out.items()}, ok, {"status": status, "status_time_s": status_time}


def factorial_grid(preset="medium", per=50.0, var=7,
                   axes=("mass_kg", "yaw_inertia_kgm2", "stability_factor", "rear_roll_stiffness_coeff")):
    """§5.3's full factorial (default: 7^4 = 2,401 runs of the medium car) as parameter arrays:
    each axis at the levels nom*(1-per/100)+(kk*(nom*(2*per/100)))/(var-1), kk = 0..var-1, the
    middle level exactly nominal; the last axis varies fastest."""
    nom = PRESETS[preset]

    def level(kk, v):
        if var == 1 or (var % 2 == 1 and kk == var // 2):
            return v
        return v * (1 - per / 100) + (kk * (v * (2 * per / 100))) / (var - 1)

    levels = [np.array([level(kk, nom[k]) for kk in range(var)]) for k in axes]
    mesh = np.meshgrid(*levels, indexing="ij")
    params = {k: np.full(var ** len(axes), v) for k, v in nom.items()}
    for k, v in zip(axes, mesh):
        params[k] = v.ravel()
    return params


def simulate_runs(runs, with_status=False):
    """The scalar oracle's interface: a list of {"params", "formulation", "tire"} -> a list of
    response dicts (None for a missing value or a run without result). Groups runs by
    (formulation, tire, duration, step) and simulates each group at once. with_status adds
    "status" and "status_time_s" to every dict (then a run without result is a dict too)."""
    groups = {}
    for i, r in enumerate(runs):
        p = r["params"]
        groups.setdefault((r["formulation"], r["tire"], p["duration_s"], p["step_s"]), []).append(i)
    out = [None] * len(runs)
    for (formulation, tire, _, _), idx in groups.items():
        keys = runs[idx[0]]["params"].keys()
        params = {k: np.array([runs[i]["params"][k] for i in idx], dtype=np.float64) for k in keys}
        res, ok, st = simulate_batch(params, formulation, tire)
        for j, i in enumerate(idx):
            if ok[j]:
                out[i] = {k: (None if math.isnan(res[k][j]) else float(res[k][j])) for k in RESPONSES}
            elif with_status:
                out[i] = {k: None for k in RESPONSES}
            if with_status:
                out[i] = dict(out[i] or {}, status=str(st["status"][j]),
                              status_time_s=None if math.isnan(st["status_time_s"][j]) else float(st["status_time_s"][j]))
    return out


def compare(count=30, grid_count=10):
    """Runs `count` varied runs (plus the three other cases below) and `grid_count` runs of the
    2,401-run factorial through appendix_b.py and this port (the factorial's as one batch of all
    2,401) and prints, per response, the largest relative difference and how many values are
    bit-identical. Exits 1 if a value is present in one and missing in the other."""
    import random
    import time
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import appendix_b
    rng = random.Random(2002)
    # the tire alone, value for value (and sign of zero) against the if/elseif chain
    xs = [0.0, -0.0, math.nan, math.inf, -math.inf, 1e300, -1e300, 5e-324, -5e-324, 9.0, -9.0]
    for p in _P:
        for q in (p, np.nextafter(p, 0), np.nextafter(p, 10)):
            xs += [float(q), -float(q)]
    xs += [rng.uniform(-12, 12) for _ in range(4000)] + [rng.gauss(0, 0.3) for _ in range(4000)]
    xs += [0.0] * (-len(xs) % 4)
    got = piecewise(np.array(xs).reshape(4, -1)).ravel()
    off = sum(not (w == h and math.copysign(1, w) == math.copysign(1, h) or math.isnan(w) and math.isnan(h))
              for w, h in zip(map(appendix_b.piecewise, xs), got))
    print(f"piecewise tire: {len(xs)} values, {off} differ from the chain")
    runs = []
    for i in range(count):
        preset = "medium" if i < (2 * count) // 3 else ("small", "suv")[i % 2]
        p = dict(PRESETS[preset])
        for k in ("mass_kg", "yaw_inertia_kgm2", "stability_factor", "rear_roll_stiffness_coeff"):
            p[k] *= rng.uniform(0.5, 1.5)
        if i % 3 == 1:
            p["steer_deg"] = rng.uniform(0.5, 4.0); p["speed_mps"] = rng.uniform(10.0, 30.0)
        if i % 10 == 9:   # hard enough to lift wheels
            p["rear_roll_stiffness_coeff"] = 2.5; p["steer_deg"] = 5.0
        runs.append({"params": p, "formulation": "thesis", "tire": "piecewise"})
    # one more of each other formulation, and the nominal medium car
    for f in ("corrected", "thesis_b_rear_sign_flipped"):
        runs.append({"params": dict(runs[0]["params"]), "formulation": f, "tire": "piecewise"})
    runs.append({"params": dict(PRESETS["medium"]), "formulation": "thesis", "tire": "piecewise"})
    # no result in the scalar oracle: zero steer (steady values 0, PER divides by 0), and a step
    # so hard that the run goes non-finite; and a two-wheel lift that keeps a result
    runs.append({"params": dict(PRESETS["medium"], steer_deg=0.0), "formulation": "thesis", "tire": "piecewise"})
    runs.append({"params": dict(PRESETS["small"], steer_deg=8.6, speed_mps=47.7, rear_roll_stiffness_coeff=3.3,
                                stability_factor=0.83, friction_load_slope=1.2),
                 "formulation": "thesis", "tire": "piecewise"})
    runs.append({"params": dict(PRESETS["small"], steer_deg=40.0, speed_mps=40.0, rear_roll_stiffness_coeff=3.0),
                 "formulation": "thesis", "tire": "piecewise"})
    # and some runs of the 2,401-run factorial, simulated here as one batch of 2,401
    grid = factorial_grid()
    picks = [0, 2400, 1200] + rng.sample(range(2401), max(0, grid_count - 3))
    grid_runs = [{"params": {k: float(v[i]) for k, v in grid.items()}, "formulation": "thesis",
                  "tire": "piecewise"} for i in picks]
    t0 = time.perf_counter()
    want = [appendix_b.simulate_or_none(r) for r in runs + grid_runs]
    t1 = time.perf_counter()
    have = simulate_runs(runs, with_status=True)
    t2 = time.perf_counter()
    gres, gok, gst = simulate_batch(grid, "thesis", "piecewise")
    t3 = time.perf_counter()
    have += [dict({k: (None if math.isnan(gres[k][i]) else float(gres[k][i])) for k in RESPONSES},
                  status=str(gst["status"][i])) for i in picks]
    statuses = [h["status"] for h in have]
    have = [None if all(h.get(k) is None for k in RESPONSES) else {k: h[k] for k in RESPONSES} for h in have]
    print(f"{len(runs)} varied runs and {len(picks)} of the 2,401-run factorial (10 s, step 1.25e-3 s): "
          f"scalar oracle {t1 - t0:.1f} s; NumPy port {t2 - t1:.2f} s for the varied runs, "
          f"{t3 - t2:.2f} s for the whole factorial; numpy {np.__version__}")
    print(f"runs without result: oracle {sum(w is None for w in want)}, port {sum(h is None for h in have)}; "
          "port's latdyn status: " + ", ".join(f"{s} {statuses.count(s)}" for s in sorted(set(statuses))))
    bad = 0
    print(f"{'response':26s} {'compared':>8s} {'identical':>9s} {'max rel diff':>13s}")
    for k in RESPONSES:
        n = same = 0; worst = 0.0
        for w, h in zip(want, have):
            wv = None if w is None else w[k]; hv = None if h is None else h[k]
            if (wv is None) != (hv is None):
                bad += 1; print(f"  {k}: oracle {wv} vs port {hv}"); continue
            if wv is None:
                continue
            n += 1; same += wv == hv and math.copysign(1, wv) == math.copysign(1, hv)
            worst = max(worst, abs(wv - hv) / max(abs(wv), 1e-300))
        print(f"{k:26s} {n:8d} {same:9d} {worst:13.3g}")
        bad += worst > 1e-12
    bad += off
    if bad:
        print(f"{bad} values missing in one and not the other, or responses apart by > 1e-12")
        sys.exit(1)


if __name__ == "__main__":
    if sys.argv[1:2] == ["--compare"]:
        compare(*[int(v) for v in sys.argv[2:4]])
    else:
        json.dump(simulate_runs(json.load(sys.stdin), with_status=sys.argv[1:2] == ["--status"]), sys.stdout)
