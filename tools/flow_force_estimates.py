#!/usr/bin/python3
"""The sizes of the forces bubbledem leaves out in a flow (docs/flow.md, "What is left out"):
Basset's history force and Saffman's lift, against the drag on the same slip, for the sphere
cases of the efficiency sweeps (rho_p = 3300 kg/m^3 in water, the bubble at its terminal rise
velocity with an immobile surface, Schiller-Naumann).

  tools/flow_force_estimates.py [--bin BUBBLEDEM] [--work DIR]

Prints a markdown table. The shear rate G comes from the computed flow (`bubbledem flow`,
flow.vtk's omega_phi at the nodes), at the particle's centre on r = 1 + R_p/R_b, the largest
over the surface; bubbles of 2 mm (Re above 400) take the 1.5 mm value of G R_b / U.
  Basset: 6 R^2 sqrt(pi rho mu) int dw/ds / sqrt(t - s) ds ~ 12 R^2 sqrt(pi rho mu) dw / sqrt(T)
    against 6 pi mu R dw over the flow's time T = R_b / U:  2 R sqrt(U / (pi nu R_b)).
  Saffman: 6.46 mu R^2 w sqrt(G / nu) against 6 pi mu R w:  0.343 R sqrt(G / nu),
    valid for Re_w << Re_G^1/2 << 1, Re_G = G R^2 / nu (an upper bound beyond: Mei 1992).
"""
import argparse
import math
import os
import pathlib
import subprocess

HERE = pathlib.Path(__file__).resolve().parent.parent
RHO, MU, G_ACC, RHO_P = 1000.0, 1e-3, 9.8, 3300.0
NU = MU / RHO


def terminal_velocity(R_b):
    def excess(U):
        re = 2 * R_b * U / NU
        cd = 24 / re * (1 + 0.15 * re ** 0.687)
        return 0.5 * RHO * U * U * cd * math.pi * R_b ** 2 - RHO * G_ACC * 4 / 3 * math.pi * R_b ** 3
    lo, hi = 1e-12, 100.0
    for _ in range(200):
        mid = math.sqrt(lo * hi)
        lo, hi = (mid, hi) if excess(mid) < 0 else (lo, mid)
    return math.sqrt(lo * hi)


def wall_vorticity(bin_, work, re):
    """omega_phi (U / R_b) on the first node rows: (radii, [rows of omega over theta])."""
    out = pathlib.Path(work) / f"flow_re{re:.6g}"
    env = dict(os.environ)
    env.setdefault("BUBBLEDEM_FLOW_CACHE", str(pathlib.Path(work) / "flow_cache"))
    subprocess.run([bin_, "flow", "--reynolds", f"{re:.9g}", "--out", str(out)], check=True,
                   env=env, capture_output=True)
    lines = (out / "flow.vtk").read_text().split("\n")
    nt, nr = map(int, lines[lines.index(next(l for l in lines if l.startswith("DIMENSIONS")))].split()[1:3])
    start = next(i for i, l in enumerate(lines) if l.startswith("POINTS")) + 1
    pts = [tuple(map(float, lines[start + k].split())) for k in range(nr * nt)]
    radii = [math.hypot(pts[i * nt][0], pts[i * nt][2]) for i in range(nr)]
    w0 = next(i for i, l in enumerate(lines) if l.startswith("SCALARS omega_phi")) + 2
    omega = [[float(lines[w0 + i * nt + j]) for j in range(nt)] for i in range(nr)]
    return radii, omega


def shear_at(radii, omega, r):
    i = max(k for k in range(len(radii) - 1) if radii[k] <= r)
    t = (r - radii[i]) / (radii[i + 1] - radii[i])
    return max(abs((1 - t) * a + t * b) for a, b in zip(omega[i], omega[i + 1]))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default=str(HERE / "build" / "bubbledem"))
    ap.add_argument("--work", default=str(HERE / "out" / "flow_force_estimates"))
    a = ap.parse_args()
    pathlib.Path(a.work).mkdir(parents=True, exist_ok=True)
    print("| d_b (mm) | Re | d_p (µm) | St = τU/R_b | Basset / drag | G R_b/U at r = 1 + a | Re_G | Saffman / drag |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    fields = {}
    for db in (0.5, 1.0, 1.5, 2.0):
        R_b = db * 5e-4
        U = terminal_velocity(R_b)
        re = 2 * R_b * U / NU
        key = min(re, 400.0) if re <= 400 else None
        if key is not None:
            fields[db] = wall_vorticity(a.bin, a.work, re)
        radii, omega = fields.get(db, fields.get(1.5))
        for dp in (10, 20, 40, 75, 150):
            R = dp * 0.5e-6
            St = 2 * RHO_P * R * R / (9 * MU) * U / R_b
            basset = 2 * R * math.sqrt(U / (math.pi * NU * R_b))
            Gn = shear_at(radii, omega, 1 + R / R_b)
            G = Gn * U / R_b
            re_g = G * R * R / NU
            saffman = 0.343 * R * math.sqrt(G / NU)
            print(f"| {db:g} | {re:.0f} | {dp} | {St:.3g} | {basset:.2f} | {Gn:.1f}"
                  f"{'' if key is not None else ' (1.5 mm)'} | {re_g:.2g} | {saffman:.2f} |")


if __name__ == "__main__":
    main()
