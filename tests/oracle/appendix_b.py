#!/usr/bin/env python3
"""Literal transcription of the dissertation's Appendix B MATLAB code (pp. 106-141), used as an
independent oracle for latdyn's `thesis` integrator. Reads a JSON list of runs on stdin, writes a
JSON list of response data on stdout. Python floats are IEEE doubles, evaluated left to right as
MATLAB evaluates the printed lines.

Each run: {"params": {canonical name: value}, "formulation": "thesis"|"corrected"|
"thesis_b_rear_sign_flipped", "tire": "piecewise"|"magic_formula"}. For "corrected" the lateral
root is taken as 2*CN/(-BN - sqrt(disc)) where BN >= 0, the form latdyn's corrected model uses.
"""
import json
import math
import sys

p01 = 0.1; p02 = 0.20; p03 = 0.31; p04 = 0.42; p05 = 0.545; p06 = 0.681; p07 = 0.85
p08 = 1.06; p09 = 1.38; p1 = 2.0; pc = 3.0; p2 = 8.7
q1 = 0.1; q2 = 0.2; q3 = 0.3; q4 = 0.4; q5 = 0.5; q6 = 0.6; q7 = 0.7; q8 = 0.8; q9 = 0.9; qp2 = 0.9


def piecewise(a_1):
    """The printed if/elseif chain (one copy instead of the listing's four)."""
    if a_1 < 0:
        x = abs(a_1)
        if x <= p01: return -((q1 / p01) * x)
        elif x <= p02: return -(((q2 - q1) / (p02 - p01)) * (x - p01) + q1)
        elif x <= p03: return -(((q3 - q2) / (p03 - p02)) * (x - p02) + q2)
        elif x <= p04: return -(((q4 - q3) / (p04 - p03)) * (x - p03) + q3)
        elif x <= p05: return -(((q5 - q4) / (p05 - p04)) * (x - p04) + q4)
        elif x <= p06: return -(((q6 - q5) / (p06 - p05)) * (x - p05) + q5)
        elif x <= p07: return -(((q7 - q6) / (p07 - p06)) * (x - p06) + q6)
        elif x <= p08: return -(((q8 - q7) / (p08 - p07)) * (x - p07) + q7)
        elif x <= p09: return -(((q9 - q8) / (p09 - p08)) * (x - p08) + q8)
        elif x <= p1: return -(((1 - q9) / (p1 - p09)) * (x - p09) + q9)
        elif x <= pc: return -1.0
        elif x <= p2: return -(((qp2 - 1) / (p2 - pc)) * (x - pc) + 1)
        else: return -qp2
    else:
        if a_1 <= p01: return (q1 / p01) * a_1
        elif a_1 <= p02: return ((q2 - q1) / (p02 - p01)) * (a_1 - p01) + q1
        elif a_1 <= p03: return ((q3 - q2) / (p03 - p02)) * (a_1 - p02) + q2
        elif a_1 <= p04: return ((q4 - q3) / (p04 - p03)) * (a_1 - p03) + q3
        elif a_1 <= p05: return ((q5 - q4) / (p05 - p04)) * (a_1 - p04) + q4
        elif a_1 <= p06: return ((q6 - q5) / (p06 - p05)) * (a_1 - p05) + q5
        elif a_1 <= p07: return ((q7 - q6) / (p07 - p06)) * (a_1 - p06) + q6
        elif a_1 <= p08: return ((q8 - q7) / (p08 - p07)) * (a_1 - p07) + q7
        elif a_1 <= p09: return ((q9 - q8) / (p09 - p08)) * (a_1 - p08) + q8
        elif a_1 <= p1: return ((1 - q9) / (p1 - p09)) * (a_1 - p09) + q9
        elif a_1 <= pc: return 1.0
        elif a_1 <= p2: return ((qp2 - 1) / (p2 - pc)) * (a_1 - pc) + 1
        else: return qp2


def magic_formula(a):
    B, C, D, E = 0.714, 1.40, 1.00, -0.20
    phi = (1 - E) * a + (E / B) * math.atan(B * a)
    return D * math.sin(C * math.atan(B * phi))


def simulate(params, formulation, tire):
    g = 9.81
    m = params["mass_kg"]; V = params["speed_mps"]; Delta = params["steer_deg"]
    t = params["duration_s"]; N = round(t / params["step_s"]); h = t / N
    b = params["cg_to_rear_axle_m"]; a = params["wheelbase_m"] - b
    hh = params["cg_height_m"]; c = 2 * params["stability_factor"] * hh
    krs = params["rear_roll_stiffness_coeff"]; mu = params["friction_mu0"]; su = params["friction_load_slope"]
    Iz = params["yaw_inertia_kgm2"]; Calpha = params["cornering_stiffness_n_per_rad"]
    f = piecewise if tire == "piecewise" else magic_formula
    y = [[0.0, 0.0] for _ in range(N + 1)]
    dVy = [0.0] * (N + 1)
    for ii in range(1, N + 1):  # MATLAB's ii = 1:N, y(ii) is y[ii-1]
        Y = y[ii - 1]
        Vx = math.sqrt((V * V) - (Y[0] * Y[0]))
        Bs = Delta * math.pi / 180
        dVy[ii] = 0.0 if ii == 1 else ((Y[0] - y[ii - 2][0]) / h)
        X = dVy[ii] + Vx * Y[1]
        Fz1 = (m * b * g / ((a + b) * 2)) + (m * b * hh * X / ((a + b) * c))
        if Fz1 < 0: Fz1 = 0.0
        Fz2 = (m * b * g / ((a + b) * 2)) - (m * b * hh * X / ((a + b) * c))
        if Fz2 < 0: Fz2 = 0.0
        Fz3 = (m * a * g / ((a + b) * 2)) - (m * a * hh * krs * X / ((a + b) * c))
        if Fz3 < 0: Fz3 = 0.0
        Fz4 = (m * a * g / ((a + b) * 2)) + (m * a * hh * krs * X / ((a + b) * c))
        if Fz4 < 0: Fz4 = 0.0
        if Fz1 == 0: Fz2 = m * b * g / ((a + b))
        if Fz2 == 0: Fz1 = m * b * g / ((a + b))
        if Fz3 == 0: Fz4 = m * a * g / ((a + b))
        if Fz4 == 0: Fz3 = m * a * g / ((a + b))
        u1 = mu - (su / (m * g)) * Fz1; u2 = mu - (su / (m * g)) * Fz2
        u3 = mu - (su / (m * g)) * Fz3; u4 = mu - (su / (m * g)) * Fz4
        a_1 = 0.0 if Fz1 == 0 else (Calpha / (u1 * Fz1)) * (((-Y[0] - a * Y[1]) / Vx) + Bs)
        a_2 = 0.0 if Fz2 == 0 else (Calpha / (u2 * Fz2)) * (((-Y[0] - a * Y[1]) / Vx) + Bs)
        a_3 = 0.0 if Fz3 == 0 else (Calpha / (u3 * Fz3)) * ((-Y[0] + b * Y[1]) / Vx)
        a_4 = 0.0 if Fz4 == 0 else (Calpha / (u4 * Fz4)) * ((-Y[0] + b * Y[1]) / Vx)
        f1, f2, f3, f4 = f(a_1), f(a_2), f(a_3), f(a_4)
        A = (su * (b * b) * (hh * hh) / ((c * c) * g * ((a + b) * (a + b)))) * (f1 + f2) + \
            (su * (a * a) * (hh * hh) * (krs * krs) / ((c * c) * g * ((a + b) * (a + b)))) * (f3 + f4)
        # the listing: 1-( P*(f1-f2) - Q*(f3-f4) ); thesis_b_rear_sign_flipped reads the rear
        # difference as (f4-f3) inside those parentheses
        rear = (f4 - f3) if formulation == "thesis_b_rear_sign_flipped" else (f3 - f4)
        Bq = 1 - (((mu * b * hh / (c * (a + b))) - (su * (b * b) * hh / (c * ((a + b) * (a + b))))) * (f1 - f2) -
                  ((mu * a * hh * krs / (c * (a + b))) - (su * (a * a) * hh * krs / (c * ((a + b) * (a + b))))) * rear)
        C_ = (((su / 4) * g * (b * b) / ((a + b) * (a + b))) - ((mu / 2) * g * b / (a + b))) * (f1 + f2) + \
             (((su / 4) * g * (a * a) / ((a + b) * (a + b))) - ((mu / 2) * g * a / (a + b))) * (f3 + f4)

        def DN_EN(w):
            Xw = dVy[ii] + Vx * w
            DN = (m * a * b / ((a + b) * Iz)) * (((mu / 2) * g - ((su / 4) * g * b / (a + b)) -
                  (su * b * (hh * hh) * (Xw * Xw) / ((c * c) * g * (a + b)))) * (f1 + f2) +
                  (hh * Xw / c) * (-mu + (su * b / (a + b))) * (f2 - f1))
            EN = (m * a * b / ((a + b) * Iz)) * (((mu / 2) * g - ((su / 4) * g * a / (a + b)) -
                  (su * a * (hh * hh) * (krs * krs) * (Xw * Xw) / ((c * c) * g * (a + b)))) * (f3 + f4) +
                  (hh * krs * Xw / c) * (mu - (su * a / (a + b))) * (f4 - f3))
            return DN - EN

        def dV(w):
            BN = 2 * A * Vx * w + Bq
            if formulation == "corrected":
                CN = C_ + A * (Vx * Vx) * (w * w) + Vx * w * Bq
            else:
                CN = C_ + A * (Vx * Vx) * (w * w) + Vx * w * (Bq + 1)
            disc = (BN * BN) - 4 * A * CN
            if formulation == "corrected" and BN >= 0:
                # latdyn's corrected root: the same root, 2*CN/(-BN - sqrt(disc)), without cancellation
                return (2 * CN) / ((-BN) - math.sqrt(disc)) if disc >= 0 else math.nan
            if abs(A) < 0.00001:
                return (-CN) / BN
            return ((-BN + math.sqrt(disc)) / (2 * A)) if disc >= 0 else math.nan

        k1 = [Y[0] + (h / 2) * dV(Y[1]), Y[1] + (h / 2) * DN_EN(Y[1])]
        k2 = [Y[0] + (h / 2) * dV(k1[1]), Y[1] + (h / 2) * DN_EN(k1[1])]
        k3 = [Y[0] + h * dV(k2[1]), Y[1] + h * DN_EN(k2[1])]
        k4 = [Y[0] + h * dV(k3[1]), Y[1] + h * DN_EN(k3[1])]
        y[ii] = [Y[j] + (1 / 3) * k1[j] - (1 / 3) * Y[j] + (2 / 3) * k2[j] - (2 / 3) * Y[j] + (1 / 3) * k3[j]
                 - (1 / 3) * Y[j] + (1 / 6) * k4[j] - (1 / 6) * Y[j] for j in range(2)]
    yb1 = [r[0] for r in y]; yb2 = [r[1] for r in y]
    if any(not math.isfinite(v) for v in yb1 + yb2):
        return None
    window = min(round(2.5 / h) + 1, N + 1)
    # latdyn measures each series along its steady value's sign: the printed lines below assume
    # Vy_ss < 0 and Omega_ss > 0, so a series of the other sign is negated before them (its steady
    # value reported as it is); a steady value of 0 has no sign, hence no times and ratios
    steady = (yb1[N - 1], yb2[N - 1])
    if yb1[N - 1] > 0:
        yb1 = [-v for v in yb1]
    if yb2[N - 1] < 0:
        yb2 = [-v for v in yb2]
    ss1 = yb1[N - 1]; ss2 = yb2[N - 1]
    T = [ii * h if yb1[ii - 1] < 0.9 * ss1 else 100 for ii in range(1, window + 1)]
    RT1 = min(T)
    T = [ii * h if abs(yb2[ii - 1]) > 0.9 * abs(ss2) else 100 for ii in range(1, window + 1)]
    RT2 = min(T)
    OS1 = OS2 = None
    if abs(min(yb1)) > abs(ss1):
        OS1 = min(ii * h if abs(yb1[ii - 1]) == abs(min(yb1)) else 100 for ii in range(1, window + 1))
    if abs(max(yb2)) > abs(ss2):
        OS2 = min(ii * h if abs(yb2[ii - 1]) == abs(max(yb2)) else 100 for ii in range(1, window + 1))
    PER1 = (abs(min(yb1)) * 180 / math.pi) / (abs(ss1) * 180 / math.pi) if ss1 != 0 else None
    PER2 = (max(abs(v) for v in yb2) * 180 / math.pi) / (abs(ss2) * 180 / math.pi) if ss2 != 0 else None
    none100 = lambda v: None if v is None or v == 100 else v
    if ss1 == 0:
        RT1 = OS1 = None
    if ss2 == 0:
        RT2 = OS2 = None
    return {
        "steady_vy_mps": steady[0], "steady_yaw_rate_radps": steady[1],
        "rise_time_vy_s": none100(RT1), "rise_time_yaw_rate_s": none100(RT2),
        "peak_time_vy_s": none100(OS1), "peak_time_yaw_rate_s": none100(OS2),
        "peak_to_steady_vy": PER1, "peak_to_steady_yaw_rate": PER2,
    }


def simulate_or_none(run):
    """MATLAB would carry NaN (or complex numbers) on; Python raises: both are no result."""
    try:
        return simulate(run["params"], run["formulation"], run["tire"])
    except (ValueError, ZeroDivisionError, OverflowError):
        return None


if __name__ == "__main__":
    json.dump([simulate_or_none(r) for r in json.load(sys.stdin)], sys.stdout)
