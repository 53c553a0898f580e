#!/usr/bin/env python3
"""The regularized Stokeslet solver's validation and convergence tables (docs/hydrodynamics.md
section 7), from `bubbledem resistance --json` runs; markdown on stdout.

  tools/stokeslet_validation.py [BUILD_DIR]     (default build; a few minutes on one core)

Sphere (d = 100 um) against Stokes in free space and against the exact series beside the no-slip
plane (`resistance sphere --plane`, Brenner; O'Neill; Dean & O'Neill; Jeffery); the cube's
hydrodynamic radius over its side against Hubbard & Douglas's 0.662; the error at each --points,
at the settings' spacing alone and extrapolated, with the observed order between levels.
"""
import json
import math
import subprocess
import sys
import tempfile
import time

BUILD = sys.argv[1] if len(sys.argv) > 1 else "build"
A, MU = 50e-6, 1e-3
FUNCS = ["xa", "ya", "yb", "xc", "yc"]


def run(args):
    with tempfile.TemporaryDirectory() as out:
        start = time.monotonic()
        text = subprocess.run([f"{BUILD}/bubbledem", "resistance", *args, "--json", "--out", out],
                              check=True, capture_output=True, text=True).stdout
        return json.loads(text), time.monotonic() - start


def wall_table():
    gaps = [50, 15, 5, 2.5]
    exact, _ = run(["sphere", "--plane", "--gap-um", *map(str, gaps)])
    solver, seconds = run(["sphere", "--plane", "--stokeslets", "--gap-um", *map(str, gaps)])
    print("| h/a | N | " + " | ".join(f"{f} (solver / exact)" for f in FUNCS) + " |")
    print("| ---: | ---: | " + " | ".join("---:" for _ in FUNCS) + " |")
    for e, s in zip(exact["gaps"], solver["gaps"]):
        cells = [f"{s[f]:.4f} / {e[f]:.4f} ({100 * (s[f] / e[f] - 1):+.1f} %)" for f in FUNCS]
        print(f"| {e['gap_over_radius']:g} | {s['points']} | " + " | ".join(cells) + " |")
    free = solver["free_space"]
    print(f"\nFree space (N = {solver['solver']['free_space_points']}): 6 pi mu a x "
          f"{free[0][0] / (6 * math.pi * MU * A):.4f}, 8 pi mu a^3 x {free[3][3] / (8 * math.pi * MU * A ** 3):.4f}; "
          f"the whole command (five solves and their coarse levels) {seconds:.0f} s.\n")


def cube_row(points):
    j, seconds = run(["cube", "--plane", "--points", str(points), "--gap-um", "50"])
    side = 2 * A * (math.pi / 6) ** (1 / 3)  # the cube of volume (4/3) pi a^3
    free = j["free_space"]
    radius = (free[0][0] + free[1][1] + free[2][2]) / 3 / (6 * math.pi * MU)
    return j["solver"]["free_space_points"], radius / side, radius / A, seconds


def convergence(points_list):
    print("| --points | N | drag error, spacing s | order | drag error, extrapolated | h/a = 1: x_a error, s | extrapolated |")
    print("| ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    brenner = 2.1255356
    previous = None
    for p in points_list:
        raw, _ = run(["sphere", "--plane", "--stokeslets", "--no-extrapolation", "--points", str(p), "--gap-um", "50"])
        ext, _ = run(["sphere", "--plane", "--stokeslets", "--points", str(p), "--gap-um", "50"])
        n = raw["solver"]["free_space_points"]
        err = abs(raw["free_space"][0][0] / (6 * math.pi * MU * A) - 1)
        err_x = abs(ext["free_space"][0][0] / (6 * math.pi * MU * A) - 1)
        order = "" if previous is None else f"{math.log(previous[1] / err) / math.log(math.sqrt(n / previous[0])):.2f}"
        wall = abs(raw["gaps"][0]["xa"] / brenner - 1)
        wall_x = abs(ext["gaps"][0]["xa"] / brenner - 1)
        print(f"| {p} | {n} | {err:.2e} | {order} | {err_x:.2e} | {wall:.2e} | {wall_x:.2e} |")
        previous = (n, err)


def main():
    print("**The sphere beside the no-slip plane** (`resistance sphere --plane --stokeslets`, the "
          "default settings, against `resistance sphere --plane`):\n")
    wall_table()
    print("**The cube in free space** (hydrodynamic radius R_h = F / (6 pi mu U) over the side L; "
          "shape factor R_h / a against the sphere of equal volume):\n")
    print("| --points | N | R_h / L | R_h / a | the command's time |")
    print("| ---: | ---: | ---: | ---: | ---: |")
    for p in (60, 250, 1000):
        n, rl, ra, seconds = cube_row(p)
        print(f"| {p} | {n} | {rl:.4f} | {ra:.4f} | {seconds:.0f} s |")
    print("\n**The regularisation's sensitivity** (the sphere in free space and at h/a = 0.1, --points 250, "
          "extrapolated):\n")
    print("| eps / sqrt(w) | N | drag / 6 pi mu a | torque / 8 pi mu a^3 | h/a = 0.1: x_a / Brenner | y_a / O'Neill |")
    print("| ---: | ---: | ---: | ---: | ---: | ---: |")
    for c in (0.4, 0.5, 0.6, 0.7):
        j, _ = run(["sphere", "--plane", "--stokeslets", "--points", "250", "--epsilon-factor", str(c), "--gap-um", "5"])
        free = j["free_space"]
        g = j["gaps"][0]
        print(f"| {c} | {j['solver']['free_space_points']} | {free[0][0] / (6 * math.pi * MU * A):.4f} | "
              f"{free[3][3] / (8 * math.pi * MU * A ** 3):.4f} | {g['xa'] / 11.4591572:.4f} | {g['ya'] / 2.26430304:.4f} |")
    print("\n**Convergence** (the sphere; the order is that of the error at spacing s against s = sqrt(area / N)):\n")
    convergence([12, 50, 200, 800])


if __name__ == "__main__":
    main()
