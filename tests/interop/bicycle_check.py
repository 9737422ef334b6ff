"""Independent reference for latdyn's maneuvers: the linear bicycle model built here from the
parameters (axle stiffness 2*C_alpha, or 2*c_alpha_f and 2*c_alpha_r where a case gives them, the
front one seen through a steering compliance c_s deg/kN as C_f/(1 + c_s*C_f);
m(vy' + V r) = Fyf + Fyr), solved with scipy.signal.
Usage: bicycle_check.py CASES.json. Each case is latdyn's `simulate --maneuver ... --json` output
with the parameters it ran; prints the worst errors and exits 1 when a tolerance is exceeded:
sine_steer gain 1 %, phase 1 deg; sine_with_dwell yaw-rate ratios 0.01, displacement per radian 2 %;
--linearize transfer-function coefficients 1e-9 relative.
"""
import json
import sys

import numpy as np
from scipy import signal


def bicycle(p):
    l, b, m, iz, ca, v = p["l"], p["b"], p["m"], p["iz"], p["c_alpha"], p["v"]
    a = l - b
    cf = 2.0 * p.get("c_alpha_f", ca)
    cr = 2.0 * p.get("c_alpha_r", ca)
    # delta_eff = delta - c_s * Fyf with Fyf = C_f * (delta_eff - kinematic angle)
    cs = np.radians(p.get("c_s", 0.0)) / 1000.0
    cf = cf / (1.0 + cs * cf)
    A = np.array([[-(cf + cr) / (m * v), (b * cr - a * cf) / (m * v) - v],
                  [(b * cr - a * cf) / (iz * v), -(a * a * cf + b * b * cr) / (iz * v)]])
    B = np.array([[cf / m], [a * cf / iz]])
    # outputs vy, r, ay = vy' + V r
    C = np.array([[1.0, 0.0], [0.0, 1.0], [A[0, 0], A[0, 1] + v]])
    D = np.array([[0.0], [0.0], [B[0, 0]]])
    return A, B, C, D


def wrap(x):
    y = (x + 180.0) % 360.0 - 180.0
    return 180.0 if y == -180.0 else y


def swd_steer(t, amp, f, dwell):
    T = 1.0 / f
    w = 2 * np.pi * f
    out = np.where(t < 0.75 * T, amp * np.sin(w * t), 0.0)
    out = np.where((t >= 0.75 * T) & (t < 0.75 * T + dwell), -amp, out)
    out = np.where((t >= 0.75 * T + dwell) & (t < T + dwell), amp * np.sin(w * (t - dwell)), out)
    return out


def main():
    cases = json.load(open(sys.argv[1]))
    worst = {"gain": 0.0, "phase": 0.0, "ratio": 0.0, "disp": 0.0, "tf": 0.0}
    failures = []
    for c in cases:
        p = c["params"]
        A, B, C, D = bicycle(p)
        out = c["latdyn"]
        if c["kind"] == "sine_steer":
            w = 2 * np.pi * p["f"]
            for k, name in [(1, "yaw_rate"), (2, "lateral_accel")]:
                _, H = signal.freqresp(signal.StateSpace(A, B, C[k:k + 1], D[k:k + 1]), w=[w])
                h = H[0]
                eg = abs(out[f"{name}_gain"] - abs(h)) / abs(h)
                ep = abs(wrap(out[f"{name}_phase_deg"] - np.degrees(np.angle(h))))
                worst["gain"] = max(worst["gain"], eg)
                worst["phase"] = max(worst["phase"], ep)
                if eg > 0.01 or ep > 1.0:
                    failures.append(f"{c['label']} {name}: gain error {eg:.3e}, phase error {ep:.3f} deg")
        elif c["kind"] == "sine_with_dwell":
            h = p["dt"]
            f, dwell = p["f"], p["dwell"]
            t = np.arange(0.0, p["duration"] + h / 2, h)
            amp = np.radians(p["delta"])
            u = swd_steer(t, amp, f, dwell)
            _, y, x = signal.lsim(signal.StateSpace(A, B, np.eye(2), np.zeros((2, 1))), u, t)
            vy, r = x[:, 0], x[:, 1]
            psi = np.concatenate([[0.0], np.cumsum(0.5 * h * (r[1:] + r[:-1]))])
            vx = np.sqrt(p["v"] ** 2 - vy ** 2)
            rate = vx * np.sin(psi) + vy * np.cos(psi)
            Y = np.concatenate([[0.0], np.cumsum(0.5 * h * (rate[1:] + rate[:-1]))])
            i0 = int(np.ceil(0.5 / f / h))
            s = np.sign(amp)
            peak = None
            for i in range(max(i0, 1), len(r) - 1):
                if -s * r[i] > 0 and -s * r[i] >= -s * r[i - 1] and -s * r[i] > -s * r[i + 1]:
                    peak = r[i]
                    break
            t0 = 1.0 / f + dwell
            r1 = np.interp(t0 + 1.0, t, r) / peak
            r175 = np.interp(t0 + 1.75, t, r) / peak
            disp = s * np.interp(1.07, t, Y) / amp
            er = max(abs(out["yaw_rate_ratio_1s"] - r1), abs(out["yaw_rate_ratio_1_75s"] - r175))
            ed = abs(out["lateral_displacement_m"] / amp - disp) / abs(disp)
            worst["ratio"] = max(worst["ratio"], er)
            worst["disp"] = max(worst["disp"], ed)
            if er > 0.01 or ed > 0.02:
                failures.append(f"{c['label']}: ratio error {er:.4f}, displacement error {ed:.3e}")
        elif c["kind"] == "linearize":
            for k, name in [(0, "vy"), (1, "yaw_rate"), (2, "lateral_accel")]:
                num, den = signal.ss2tf(A, B, C[k:k + 1], D[k:k + 1])
                num = np.trim_zeros(num[0], "f")
                mine = [out[f"bicycle_{name}_num_{j}"] for j in range(len(num))]
                dens = [out[f"bicycle_den_{j}"] for j in range(3)]
                for x, ref in list(zip(mine, num)) + list(zip(dens, den)):
                    e = abs(x - ref) / max(abs(ref), 1e-300)
                    worst["tf"] = max(worst["tf"], e)
                    if e > 1e-9:
                        failures.append(f"{c['label']} {name}: coefficient {x} vs {ref}")
    print(json.dumps(worst))
    if failures:
        print("\n".join(failures))
        sys.exit(1)


main()
