#!/usr/bin/env python3
"""A small sweep from Python: the collision angle phi against the release offset x0.

The sphere at theta = 55.4 deg under the paper film model, released at five offsets; each run
stops at film rupture (D), enough for phi. Plots phi(x0), the runs that ruptured the film filled,
with the critical offset R_c from bubbledem.critical(), and saves sweep_x0.png (docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 examples/sweep_x0.py --out out/sweep
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt

import bubbledem

X0_UM = [0.0, 100.0, 200.0, 300.0, 400.0]
SETTINGS = {"film.model": "paper", "run.stop_at": "D"}


def sweep():
    rows = []
    for x0 in X0_UM:
        run = bubbledem.simulate(shape="sphere", theta_deg=55.4, x0_um=x0, settings=SETTINGS)
        s = run.summary
        rows.append((x0, s["collision_angle_deg"], s["t_D_s"] is not None, run))
        print(f"x0 {x0:6.1f} um: phi {s['collision_angle_deg']:6.2f} deg, "
              f"{'rupture at %.1f ms' % (s['t_D_s'] * 1e3) if s['t_D_s'] else 'no rupture'}")
    return rows


def plot(rows, critical, path):
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 4.2), width_ratios=[1.4, 1])
    x0 = [r[0] for r in rows]
    phi = [r[1] for r in rows]
    ax.plot(x0, phi, "-", color="0.6", zorder=1)
    for x, p, ruptured, _ in rows:
        ax.scatter(x, p, s=50, zorder=2, color="tab:blue",
                   facecolors="tab:blue" if ruptured else "white")
    ax.scatter([], [], s=50, color="tab:blue", label="film ruptured (D)")
    ax.scatter([], [], s=50, color="tab:blue", facecolors="white", label="no rupture")
    ax.axvline(critical["critical_offset_um"], color="tab:red", ls="--",
               label=f"R_c = {critical['critical_offset_um']:.0f} um, "
                     f"phi_c = {critical['critical_angle_deg']:.1f} deg")
    ax.set_xlabel("release offset x0 (um)")
    ax.set_ylabel("collision angle phi (deg)")
    ax.set_title("sphere, theta 55.4 deg, paper film model")
    ax.legend(loc="upper left")
    for x, _, _, run in rows:  # the paths, from the trajectory's numpy columns
        t = run.trajectory
        ax2.plot(t["x_m"] * 1e6, t["z_m"] * 1e6, label=f"x0 = {x:.0f} um")
    r_b = bubbledem.config()["bubble.radius_um"]
    ax2.add_patch(plt.Circle((0, 0), r_b, color="lightblue", alpha=0.6))
    ax2.set_aspect("equal")
    ax2.set_xlim(-50, 950)
    ax2.set_ylim(-100, 1600)
    ax2.set_xlabel("x (um)")
    ax2.set_ylabel("z (um)")
    ax2.set_title("paths to film rupture (D)")
    ax2.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/sweep_x0", help="output directory")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    rows = sweep()
    critical = bubbledem.critical(shape="sphere", theta_deg=55.4,
                                  settings={"film.model": "paper", "critical.tolerance_um": 1.0})
    print(f"R_c {critical['critical_offset_um']:.2f} um, phi_c {critical['critical_angle_deg']:.2f} deg")
    rows[2][3].save(os.path.join(args.out, "run_x0_200"))  # the files `simulate` writes
    # Checks that make the example a test: phi grows with x0, the inner runs rupture the film.
    phis = [r[1] for r in rows]
    assert all(a < b for a, b in zip(phis, phis[1:])), phis
    assert rows[0][2] and rows[1][2], "the central releases must reach film rupture"
    png = os.path.join(args.out, "sweep_x0.png")
    plot(rows, critical, png)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
