#!/usr/bin/env python3
"""Independent cross-check of the short-term golden values (plain Python, no packages).

Re-implements, from docs/models/cfe.md §2 and §4 as printed (magnitude forms, not the complex
form the Rust code uses), the heave, pitch and VBM RAOs, the PM spectrum of docs/models/waves.md §2
and a trapezoidal integral on a much finer grid, for the worked example
workbooks/short_term_fast_ferry.xlsx, and compares the RMS values with the golden JSON.
Expected agreement: about 0.1 % (the spec allows 0.5 % for an independent check).

    python3 tools/crosscheck_short_term.py
"""
import json
import math
import os

G, RHO, KN = 9.81, 1025.0, 1852.0 / 3600.0
L, B0, T, CB = 88.0, 17.1, 2.7, 0.40
V, MU = 38.0 * KN, math.radians(150.0)
HS, TZ = 2.5, 6.5
TP = TZ / 0.710371  # γ = 1 (docs/models/waves.md §2)


def spectrum(w):
    wp = 2 * math.pi / TP
    return 5.0 / 16.0 * HS**2 * wp**4 / w**5 * math.exp(-1.25 * (wp / w) ** 4)


def raos(w):
    k = w * w / G
    c = math.cos(MU)
    alpha = 1 - w * V * c / G
    ke = abs(k * c)
    B = CB * B0
    kappa = math.exp(-k * T)
    A = 2 * math.sin(k * B * alpha**2 / 2) * math.exp(-k * T * alpha**2)
    f = math.sqrt((1 - k * T) ** 2 + (A * A / (k * B * abs(alpha) ** 3)) ** 2)
    eta = 1 / math.sqrt((1 - 2 * k * T * alpha**2) ** 2 + (A * A / (k * B * alpha**2)) ** 2)
    u = ke * L / 2
    F = kappa * f * math.sin(u) / u
    Gp = kappa * f * 24 / ((ke * L) ** 2 * L) * (math.sin(u) - u * math.cos(u))
    x = ke * L
    fn2 = V * V / (G * L)
    cbp = max(CB, 0.6)
    psi = 2.5 * (1 - cbp)
    fc = (1 - psi) ** 2 + 0.6 * alpha * (2 - psi)
    phi = kappa * (1 - k * T) / x**2 * (1 - math.cos(x / 2) - x / 4 * math.sin(x / 2)) * (1 + 3 * fn2) * fc * abs(c) ** (1 / 3)
    return eta * abs(F), eta * abs(Gp), abs(phi) * RHO * G * B0 * L * L


def main():
    wp = 2 * math.pi / TP
    lo, hi, n = 0.2 * wp, 6 * wp, 200001
    h = (hi - lo) / (n - 1)
    m = [0.0, 0.0, 0.0]
    for i in range(n):
        w = lo + i * h
        s = spectrum(w) * (0.5 if i in (0, n - 1) else 1.0) * h
        hv, pt, vb = raos(w)
        m[0] += hv * hv * s
        m[1] += pt * pt * s
        m[2] += vb * vb * s
    mine = {
        "heave_rms_m": math.sqrt(m[0]),
        "pitch_rms_deg": math.degrees(math.sqrt(m[1])),
        "vbm_rms_mnm": math.sqrt(m[2]) / 1e6,
    }
    here = os.path.dirname(os.path.abspath(__file__))
    golden = json.load(open(os.path.join(here, "..", "tests", "golden", "short_term_fast_ferry.json")))["results"]
    worst = 0.0
    for k, v in mine.items():
        r = v / golden[k] - 1
        worst = max(worst, abs(r))
        print(f"{k:16s} independent {v:.6f}  golden {golden[k]:.6f}  difference {100 * r:+.4f} %")
    print("OK" if worst < 0.005 else "MISMATCH")


if __name__ == "__main__":
    main()
