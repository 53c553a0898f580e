#!/usr/bin/python3
"""Draws the six irregular particles: /usr/bin/python3 tools/plot_shapes.py (Debian python3-matplotlib) [OUT.png]

Reads assets/meshes/irregular-a.obj ... irregular-f.obj (polygon faces) and writes
docs/images/irregular_shapes.png: each particle in two views (oblique, and looking down its
shortest principal axis), same scale, with its sphericity from the OBJ header.
"""
import pathlib
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
NAMES = [f"irregular-{c}" for c in "abcdef"]


def read_obj(path):
    verts, faces, sph = [], [], None
    for line in path.read_text().splitlines():
        if line.startswith("v "):
            verts.append([float(x) for x in line.split()[1:4]])
        elif line.startswith("f "):
            faces.append([int(tok.split("/")[0]) - 1 for tok in line.split()[1:]])
        elif m := re.search(r"sphericity ([0-9.]+)", line):
            sph = float(m.group(1))
    return np.array(verts), faces, sph


def draw(ax, verts, faces, elev, azim, light):
    polys = [verts[f] for f in faces]
    shades = []
    for p in polys:
        n = np.cross(p[1] - p[0], p[2] - p[0])
        n /= np.linalg.norm(n)
        shades.append(0.35 + 0.65 * max(0.0, float(n @ light)))
    colors = [(0.78 * s, 0.62 * s, 0.45 * s) for s in shades]
    ax.add_collection3d(Poly3DCollection(polys, facecolors=colors, edgecolors="k", linewidths=0.6))
    r = 75
    ax.set_xlim(-r, r), ax.set_ylim(-r, r), ax.set_zlim(-r, r)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=elev, azim=azim)
    ax.set_axis_off()


def main():
    out = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "docs/images/irregular_shapes.png"
    fig = plt.figure(figsize=(12, 4.6))
    for i, name in enumerate(NAMES):
        verts, faces, sph = read_obj(ROOT / "assets/meshes" / f"{name}.obj")
        for row, (elev, azim) in enumerate([(22, -58), (90, -90)]):
            ax = fig.add_subplot(2, 6, row * 6 + i + 1, projection="3d")
            e, a = np.radians(elev), np.radians(azim)
            light = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
            light = 0.8 * light + 0.6 * np.array([0.0, 0.0, 1.0])
            draw(ax, verts, faces, elev, azim, light / np.linalg.norm(light))
            if row == 0:
                ax.set_title(f"{name}\nsphericity {sph:.3f}", fontsize=10)
    fig.text(0.5, 0.01, "top: oblique view; bottom: looking down the shortest principal axis (z). "
             "Volume-equivalent diameter 100 µm; axes span ±75 µm.", ha="center", fontsize=9)
    fig.subplots_adjust(left=0, right=1, top=0.9, bottom=0.05, wspace=0, hspace=0)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
