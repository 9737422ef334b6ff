"""Independent reference for latdyn's closed loop: the same pure-pursuit driver (Coulter 1992; target
the path's point at x = X + V*T_p, delta_c = gain*atan(2*l*e_y/l_t^2), delta' = (delta_c - delta)/tau
held to the rate limit) closed around the linear bicycle model (axle stiffness 2*C_alpha,
m(vy' + V r) = Fyf + Fyr) and the planar pose, integrated here by scipy's DOP853.
Usage: closed_loop_check.py CASES.json. Each case names its parameters, its path table (CSV x_m, y_m)
and latdyn's time series (CSV from `simulate --maneuver path_following --timeseries`). Prints the worst
errors and exits 1 when Y(X) differs by more than 1 cm or delta by more than 0.01 deg, or when a case
leaves the linear range (|a_y| > 0.1 g).
"""
import json
import sys

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp


def closed_loop(p, px, py, t):
    l, b, m, iz, ca, v = p["l"], p["b"], p["m"], p["iz"], p["c_alpha"], p["v"]
    a = l - b
    cf = cr = 2.0 * ca
    preview = v * p["t_p"]
    limit = np.radians(p["rate_limit_degps"]) / p["i_s"] if p["rate_limit_degps"] > 0 else np.inf

    def rhs(_t, s):
        vy, r, x, y, psi, delta = s
        alpha_f = (vy + a * r) / v - delta
        alpha_r = (vy - b * r) / v
        fyf, fyr = -cf * alpha_f, -cr * alpha_r
        dvy = (fyf + fyr) / m - v * r
        dr = (a * fyf - b * fyr) / iz
        dx = v * np.cos(psi) - vy * np.sin(psi)
        dy = v * np.sin(psi) + vy * np.cos(psi)
        ty = np.interp(x + preview, px, py)
        ey = np.cos(psi) * (ty - y) - np.sin(psi) * preview
        commanded = p["gain"] * np.arctan(2.0 * l * ey / (preview**2 + (ty - y) ** 2))
        ddelta = np.clip((commanded - delta) / p["tau"], -limit, limit)
        return [dvy, dr, dx, dy, r, ddelta]

    sol = solve_ivp(rhs, (t[0], t[-1]), [0.0] * 6, method="DOP853", t_eval=t, rtol=1e-11, atol=1e-12, max_step=0.005)
    assert sol.success, sol.message
    return sol.y


def main():
    cases = json.load(open(sys.argv[1]))
    worst = {"y_m": 0.0, "delta_deg": 0.0, "ay_g": 0.0}
    failures = []
    for c in cases:
        path = pd.read_csv(c["path"])
        ts = pd.read_csv(c["timeseries"])
        t = ts["t_s"].to_numpy()
        ref = closed_loop(c["params"], path.iloc[:, 0].to_numpy(), path.iloc[:, 1].to_numpy(), t)
        # Y over X: scipy's at latdyn's X
        y_err = np.max(np.abs(ts["lateral_position_m"].to_numpy() - np.interp(ts["longitudinal_position_m"], ref[2], ref[3])))
        d_err = np.max(np.abs(ts["road_wheel_angle_deg"].to_numpy() - np.degrees(ref[5])))
        ay = np.nanmax(np.abs(ts["lateral_accel_mps2"].to_numpy())) / 9.81
        print(f"{c['label']}: Y(X) {y_err:.3e} m, delta {d_err:.3e} deg, max a_y {ay:.3f} g, "
              f"peak delta {np.degrees(np.max(np.abs(ref[5]))):.3f} deg")
        worst = {k: max(worst[k], e) for k, e in zip(worst, (y_err, d_err, ay))}
        if y_err > 0.01 or d_err > 0.01 or ay > 0.1:
            failures.append(c["label"])
    print("worst:", ", ".join(f"{k} {v:.3e}" for k, v in worst.items()))
    if failures:
        print("FAILED:", ", ".join(failures))
        sys.exit(1)


if __name__ == "__main__":
    main()
