"""Independent reference for latdyn's `corrected` formulation with krf, Ackermann steer and the
FMVSS 126 slowly increasing steer, written from the dissertation's chapter 4 and Appendix A:

  m(Vy' + Vx r) = Fy1 + Fy2 + Fy3 + Fy4,   Iz r' = a(Fy1 + Fy2) - b(Fy3 + Fy4)     (4.1, 4.2)
  Fz1,2 = m b/l (g/2 +- h krf X/c),  Fz3,4 = m a/l (g/2 -+ h krs X/c),  X = Vy' + Vx r  (4.3-4.6)
  Fy = f(alpha_bar) mu Fz,  alpha_bar = C_alpha tan(alpha)/(mu Fz),  mu = mu0 - su Fz/(m g)  (A.8, A.9)
  tan(alpha) = delta_i - (Vy + a r)/Vx front, (-Vy + b r)/Vx rear (A.10, A.11 with the steer
  added as Appendix B adds it), Vx = sqrt(V^2 - Vy^2).

X is implicit (the loads depend on it): it is solved at every evaluation by scipy's brentq on
X - sum(Fy(X))/m = 0 to ~1e-15 relative. Time stepping: classic RK4 at latdyn's h, steer read at
t, t + h/2, t + h. The front wheels' angles: tan(delta) = l/R, full Ackermann
tan(delta_1,2) = l/(R +- c/2) (wheel 1 outer for delta > 0), each moving ackermann_pct/100 of the
way from delta to its full-Ackermann angle.

Usage: corrected_model.py trajectories|sis CASES.json. Prints the worst differences as JSON and
exits 1 when a tolerance is exceeded.
"""
import json
import math
import os
import sys

import numpy as np
import pyarrow.parquet as pq
from scipy.optimize import brentq

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "oracle"))
from appendix_b import piecewise  # noqa: E402  (Appendix A.1's f(alpha_bar), transcribed)

G = 9.81
# both integrate RK4 at the same h and stage times; latdyn stops its load loop at
# |g(X) - X| <= 1e-12 (1 + |X|), this script solves X to ~1e-15, and the stable dynamics carry a
# per-stage error of ~1e-12 to at most ~1e-11 of a signal's peak over a run: 1e-10 leaves 10x
TRAJECTORY_TOL = 1e-10
# A from the same samples by two least-squares codes: rounding only
FIT_TOL = 1e-11
# A from this model's own ramp is a weighted mean of the fitted samples: the trajectories' tolerance
MODEL_SIS_TOL = TRAJECTORY_TOL


class WheelLift(Exception):
    pass


class Car:
    def __init__(self, p):
        self.l = p["wheelbase_m"]
        self.b = p["cg_to_rear_axle_m"]
        self.a = self.l - self.b
        self.m = p["mass_kg"]
        self.iz = p["yaw_inertia_kgm2"]
        self.hcg = p["cg_height_m"]
        self.c = 2.0 * p["stability_factor"] * self.hcg
        self.krs = p["rear_roll_stiffness_coeff"]
        self.krf = p["front_roll_stiffness_coeff"]
        self.mu0 = p["friction_mu0"]
        self.su = p["friction_load_slope"]
        self.ca = p["cornering_stiffness_n_per_rad"]
        self.v = p["speed_mps"]
        self.ack = p["ackermann_pct"] / 100.0

    def wheel_angles(self, d):
        if d == 0.0 or self.ack == 0.0:
            return d, d
        r = self.l / math.tan(d)
        outer = math.atan(self.l / (r + self.c / 2.0))
        inner = math.atan(self.l / (r - self.c / 2.0))
        return d + self.ack * (outer - d), d + self.ack * (inner - d)

    def loads(self, x):
        front = self.m * self.b / self.l
        rear = self.m * self.a / self.l
        return (front * (G / 2.0 + self.hcg * self.krf * x / self.c),
                front * (G / 2.0 - self.hcg * self.krf * x / self.c),
                rear * (G / 2.0 - self.hcg * self.krs * x / self.c),
                rear * (G / 2.0 + self.hcg * self.krs * x / self.c))

    def tire_forces(self, vy, r, x, d):
        vx = math.sqrt(self.v * self.v - vy * vy)
        d1, d2 = self.wheel_angles(d)
        front = -(vy + self.a * r) / vx
        rear = (-vy + self.b * r) / vx
        out = []
        for tan_alpha, fz in zip((front + d1, front + d2, rear, rear), self.loads(x)):
            if fz <= 0.0:
                raise WheelLift(f"wheel lift at X = {x}")
            mu = self.mu0 - self.su * fz / (self.m * G)
            out.append(piecewise(self.ca * tan_alpha / (mu * fz)) * mu * fz)
        return vx, out

    def solve_x(self, vy, r, d, guess):
        res = lambda x: sum(self.tire_forces(vy, r, x, d)[1]) / self.m - x
        f0 = res(guess)
        # the residual falls with slope ~ -1, so the root lies near guess + f0
        centre, half = guess + f0, 0.5 * abs(f0) + 1e-9 * (1.0 + abs(guess))
        lo, hi = centre - half, centre + half
        while res(lo) < 0.0:
            lo -= 2.0 * (hi - lo)
        while res(hi) > 0.0:
            hi += 2.0 * (hi - lo)
        return brentq(res, lo, hi, xtol=1e-15, rtol=4 * np.finfo(float).eps, maxiter=200)

    def rates(self, vy, r, d, guess):
        x = self.solve_x(vy, r, d, guess)
        vx, fy = self.tire_forces(vy, r, x, d)
        vy_dot = sum(fy) / self.m - vx * r
        r_dot = (self.a * (fy[0] + fy[1]) - self.b * (fy[2] + fy[3])) / self.iz
        return vy_dot, r_dot, x


def steer_rad(p, kind):
    """Road-wheel steer delta(t) of the maneuver, written from its definition."""
    d0, rate, f = p["steer_deg"], p["steer_rate_degps"], p["frequency_hz"]
    if kind == "step_steer":
        return lambda t: math.radians(d0)
    if kind == "ramp_steer":
        return lambda t: math.radians(math.copysign(min(rate * t, abs(d0)), d0))
    if kind == "sine_steer":
        return lambda t: math.radians(d0 * math.sin(2.0 * math.pi * f * t))
    raise ValueError(kind)


def integrate(p, kind, stop_accel=None):
    """RK4 from rest; returns t, delta, Vy, r, a_y at every sample (a_y = the solved X)."""
    car = Car(p)
    n = round(p["duration_s"] / p["step_s"])
    h = p["duration_s"] / n
    delta = steer_rad(p, kind)
    vy, r, x = 0.0, 0.0, 0.0
    rows = []
    for i in range(n + 1):
        t = i * h
        d1, r1, x = car.rates(vy, r, delta(t), x)
        rows.append((t, delta(t), vy, r, x))
        if i == n or (stop_accel is not None and abs(x) >= stop_accel):
            break
        d2, r2, x2 = car.rates(vy + 0.5 * h * d1, r + 0.5 * h * r1, delta(t + 0.5 * h), x)
        d3, r3, x3 = car.rates(vy + 0.5 * h * d2, r + 0.5 * h * r2, delta(t + 0.5 * h), x2)
        d4, r4, _ = car.rates(vy + h * d3, r + h * r3, delta((i + 1) * h), x3)
        vy += h / 6.0 * (d1 + 2.0 * d2 + 2.0 * d3 + d4)
        r += h / 6.0 * (r1 + 2.0 * r2 + 2.0 * r3 + r4)
    return {k: np.array(v) for k, v in zip(["t", "delta", "vy", "r", "ay"], zip(*rows))}


def latdyn_series(path):
    t = pq.read_table(path).to_pydict()
    return {"t": np.array(t["t_s"]), "delta": np.radians(np.array(t["road_wheel_angle_deg"])),
            "vy": np.array(t["vy_mps"]), "r": np.array(t["yaw_rate_radps"]),
            "ay": np.array(t["lateral_accel_mps2"])}


def rel_diff(mine, theirs):
    """Worst difference over the run relative to the signal's peak."""
    return float(np.max(np.abs(mine - theirs)) / np.max(np.abs(theirs)))


def compare_series(label, mine, theirs, n, tol, failures, worst):
    for k in ["delta", "vy", "r", "ay"]:
        e = rel_diff(mine[k][:n], theirs[k][:n])
        worst[k] = max(worst.get(k, 0.0), e)
        if not e <= tol:
            failures.append(f"{label} {k}: worst difference {e:.3e} of the peak (tolerance {tol:.0e})")


def trajectories(cases):
    worst, failures, groups, krf_runs = {}, [], {}, {}
    for c in cases:
        mine = integrate(c["params"], c["kind"])
        theirs = latdyn_series(c["timeseries"])
        assert len(mine["t"]) == len(theirs["t"]), c["label"]
        compare_series(c["label"], mine, theirs, len(mine["t"]), TRAJECTORY_TOL, failures, worst)
        if c["kind"] != "step_steer":
            continue
        # the steady value: the printed code's yb2(N), the sample before the last, under `thesis`
        # metrics; the last sample under `iso7401`
        metrics = c["latdyn"]["model"].split("/")[-1]  # formulation/tire/integrator/metrics
        steady = mine["r"][-2] if metrics == "thesis" else mine["r"][-1]
        e = abs(steady - c["latdyn"]["steady_yaw_rate_radps"]) / abs(steady)
        worst["steady_yaw_rate"] = max(worst.get("steady_yaw_rate", 0.0), e)
        if not e <= TRAJECTORY_TOL:
            failures.append(f"{c['label']}: steady yaw rate differs by {e:.3e}")
        if c.get("group"):
            groups.setdefault(c["group"], []).append((steady, c["latdyn"]["steady_yaw_rate_radps"]))
        if (c.get("group") or "").endswith("krf"):
            krf_runs.setdefault(c["group"], []).append((c["params"]["front_roll_stiffness_coeff"], steady))
    # krf and Ackermann matter: within a group (one of them varied) the steady yaw rates spread
    # far beyond the tolerance, in both models
    effects = {}
    for g, runs in groups.items():
        for which, vals in [("python", [m for m, _ in runs]), ("latdyn", [t for _, t in runs])]:
            spread = (max(vals) - min(vals)) / max(abs(v) for v in vals)
            effects[f"{g} ({which})"] = spread
            if not spread > 1000 * TRAJECTORY_TOL:
                failures.append(f"{g}: the {which} steady yaw rates {vals} barely differ ({spread:.2e})")
    # more front load transfer is more understeer (§3, the anti-roll bar): the yaw rate falls with krf
    for g, runs in krf_runs.items():
        rates = [r for _, r in sorted(runs)]
        if not all(x > y for x, y in zip(rates, rates[1:])):
            failures.append(f"{g}: steady yaw rate does not fall as krf rises: {sorted(runs)}")
    print(json.dumps({"worst": worst, "spread of steady yaw rate": effects}))
    return failures


def sis_from(delta_rad, ay, ratio):
    """FMVSS 126 S5.1.1: steering-wheel angle at 0.3 g from the line through 0.1-0.375 g."""
    a = np.abs(ay)
    end = int(np.argmax(a >= 0.375 * G))
    assert a[end] >= 0.375 * G, "0.375 g not reached"
    use = (a[:end] >= 0.1 * G)
    slope, icept = np.polyfit(a[:end][use], ratio * np.degrees(delta_rad[:end][use]), 1)
    return float(icept + slope * 0.3 * G), end


def sis(cases):
    worst, failures = {"fit": 0.0, "model": 0.0, "ramp": 0.0, "amplitude": 0.0}, []
    for c in cases:
        p, swd = c["params"], c["latdyn"]
        ratio = p["steering_ratio"]
        theirs = latdyn_series(c["timeseries"])
        a_fit, end = sis_from(theirs["delta"], theirs["ay"], ratio)
        q = dict(p, steer_rate_degps=13.5 / ratio, steer_deg=89.0, duration_s=20.0)
        mine = integrate(q, "ramp_steer", stop_accel=0.375 * G)
        a_model, _ = sis_from(mine["delta"], mine["ay"], ratio)
        n = len(mine["t"])
        w = {}
        compare_series(c["label"] + " ramp", mine, theirs, n, TRAJECTORY_TOL, failures, w)
        worst["ramp"] = max(worst["ramp"], max(w.values()))
        a_latdyn = swd["sis_steer_at_0_3g_deg"]
        amp = swd["sine_with_dwell_amplitude_deg"]
        rule = p["amplitude_scale"] * a_latdyn / ratio
        swd_series = latdyn_series(c["swd_timeseries"])
        amp_used = float(np.max(np.abs(np.degrees(swd_series["delta"]))))
        e_fit = abs(a_fit - a_latdyn) / abs(a_fit)
        e_model = abs(a_model - a_latdyn) / abs(a_model)
        e_amp = max(abs(amp - rule), abs(amp_used - rule)) / abs(rule)
        worst["fit"] = max(worst["fit"], e_fit)
        worst["model"] = max(worst["model"], e_model)
        worst["amplitude"] = max(worst["amplitude"], e_amp)
        print(f"{c['label']}: A latdyn {a_latdyn:.12f}, numpy fit of latdyn's ramp {a_fit:.12f}, "
              f"python model {a_model:.12f} deg; road-wheel amplitude {amp_used:.12f} deg")
        if not e_fit <= FIT_TOL:
            failures.append(f"{c['label']}: A {a_latdyn} vs numpy's fit of latdyn's ramp {a_fit} ({e_fit:.2e})")
        if not e_model <= MODEL_SIS_TOL:
            failures.append(f"{c['label']}: A {a_latdyn} vs the python model's {a_model} ({e_model:.2e})")
        if not e_amp <= 1e-12:
            failures.append(f"{c['label']}: amplitude {amp} (run: {amp_used}) vs scale x A / ratio = {rule}")
    print(json.dumps({"worst": worst}))
    return failures


def main():
    cases = json.load(open(sys.argv[2]))
    failures = {"trajectories": trajectories, "sis": sis}[sys.argv[1]](cases)
    if failures:
        print("\n".join(failures))
        sys.exit(1)


main()
