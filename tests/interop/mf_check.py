"""Independent check of `latdyn tire --json`: the pure lateral force Fy0(alpha, Fz) at zero camber
transcribed from Pacejka, *Tire and Vehicle Dynamics* (MF 5.2: 2nd ed. eqs. 4.E19-4.E30; MF 6.1:
3rd ed. eqs. 4.E19-4.E30 with the pressure terms), camber terms dropped, with its own .tir reader
and numpy. Not a port of latdyn's code.

usage: mf_check.py FILE.tir LATDYN.json  -> prints the largest relative differences, exit 1 above 1e-12
"""

import json
import sys

import numpy as np

TOL = 1e-12
EPS_Y = 1e-6  # small number in By's denominator (the value latdyn documents)
A_MU = 10.0  # degressive friction factor A_mu (3rd ed. eq. 4.E8)


def read_tir(path):
    """Every `KEY = number` of the file, keys upper-case; strings kept as strings."""
    out = {}
    with open(path, encoding="latin-1") as f:
        for raw in f:
            line = raw.strip()
            if not line or line[0] in "!$[{%" or "=" not in line:
                continue
            key, value = line.split("=", 1)
            key = key.strip().upper()
            value = value.split("$", 1)[0].strip()
            if key in out or value == "":
                continue
            try:
                out[key] = float(value)
            except ValueError:
                out[key] = value.strip("'\"")
    return out


def fy0(p, alpha, fz, pressure):
    """Fy0 in ISO-W at alpha* = alpha (tan of the slip angle), load fz (arrays broadcast)."""
    g = lambda k, d=0.0: float(p.get(k, d))
    fittyp = int(g("FITTYP", 0)) if "FITTYP" in p else None
    fmt = str(p.get("PROPERTY_FILE_FORMAT", "")).upper()
    mf6 = fittyp in (61, 62) or (fittyp is None and fmt.replace("_", "") in ("MF61", "MF62"))
    LFZO, LMUY, LKY, LCY, LEY, LHY, LVY = (g(k, 1.0) for k in ("LFZO", "LMUY", "LKY", "LCY", "LEY", "LHY", "LVY"))
    Fz0 = g("FNOMIN")
    Fz0p = Fz0 * LFZO  # eq. 4.E1
    dfz = (fz - Fz0p) / Fz0p  # eq. 4.E2a
    if mf6 and g("NOMPRES") > 0 and pressure > 0:
        dpi = (pressure - g("NOMPRES")) / g("NOMPRES")  # eq. 4.E2b
    else:
        dpi = 0.0
    Cy = g("PCY1") * LCY  # 4.E21
    if mf6:
        muy = (g("PDY1") + g("PDY2") * dfz) * (1 + g("PPY3") * dpi + g("PPY4") * dpi**2) * LMUY  # 4.E23
        Kya = (
            g("PKY1") * Fz0p * (1 + g("PPY1") * dpi)
            * np.sin(g("PKY4") * np.arctan(fz / ((g("PKY2")) * (1 + g("PPY2") * dpi) * Fz0p)))
            * LKY
        )  # 4.E25
        lmuy_prime = A_MU * LMUY / (1 + (A_MU - 1) * LMUY)  # 4.E8
        SVy = fz * (g("PVY1") + g("PVY2") * dfz) * LVY * lmuy_prime  # 4.E29
    else:
        muy = (g("PDY1") + g("PDY2") * dfz) * LMUY
        Kya = g("PKY1") * Fz0 * np.sin(2 * np.arctan(fz / (g("PKY2") * Fz0 * LFZO))) * LFZO * LKY
        SVy = fz * (g("PVY1") + g("PVY2") * dfz) * LVY * LMUY
    Dy = muy * fz  # 4.E22
    SHy = (g("PHY1") + g("PHY2") * dfz) * LHY  # 4.E27 at zero camber
    ay = alpha + SHy  # 4.E20
    Ey = (g("PEY1") + g("PEY2") * dfz) * (1 - g("PEY3") * np.sign(ay)) * LEY  # 4.E24
    Ey = np.minimum(Ey, 1.0)  # Ey <= 1
    By = Kya / (Cy * Dy + EPS_Y * np.where(Dy < 0, -1.0, 1.0))  # 4.E26
    Fy = Dy * np.sin(Cy * np.arctan(By * ay - Ey * (By * ay - np.arctan(By * ay)))) + SVy  # 4.E19
    return Fy, Kya, np.abs(muy)


def main():
    tir, js = sys.argv[1], sys.argv[2]
    p = read_tir(tir)
    with open(js) as f:
        doc = json.load(f)
    pressure = doc["pressure_pa"]
    pts = doc["points"]
    fz = np.array([q["load_n"] for q in pts])
    alpha = np.tan(np.radians(np.array([q["slip_deg"] for q in pts])))
    got = np.array([q["fy_n"] for q in pts])
    want, _, _ = fy0(p, alpha, fz, pressure)
    rel_fy = np.abs(got - want) / np.abs(want)
    loads = np.array([q["load_n"] for q in doc["loads"]])
    _, kya, mu = fy0(p, np.zeros_like(loads), loads, pressure)
    rel_k = np.abs(np.array([q["cornering_stiffness_n_per_rad"] for q in doc["loads"]]) - kya) / np.abs(kya)
    rel_mu = np.abs(np.array([q["friction"] for q in doc["loads"]]) - mu) / np.abs(mu)
    worst = max(rel_fy.max(), rel_k.max(), rel_mu.max())
    print(f"{tir}: {len(pts)} points, max relative difference Fy {rel_fy.max():.3e}, Kya {rel_k.max():.3e}, mu {rel_mu.max():.3e}")
    if not worst <= TOL:
        i = int(np.argmax(rel_fy))
        print(f"worst Fy at Fz {fz[i]}, alpha* {alpha[i]}: latdyn {got[i]!r}, reference {want[i]!r}")
        sys.exit(1)


if __name__ == "__main__":
    main()
