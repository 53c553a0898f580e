#!/usr/bin/python3
"""Interception in the computed flow against Weber & Paddock (docs/flow.md, "Validation"): a
d_p = 20 um particle, the film forces off, a 1 nm collision gap, gravity off, past a 1 mm
bubble at U = Re mm/s, on an immobile and a mobile surface; the potential flow's f(1 + a)
beside.

  tools/flow_interception.py [--bin BUBBLEDEM] [--out DIR] [--density-kg-m3 RHO] [--re RE ...]
      [--set KEY=VALUE ...]

Prints a markdown table. Each run is `bubbledem efficiency experiments/efficiency.toml` with
the settings below; the flows are solved once into $BUBBLEDEM_FLOW_CACHE (default
DIR/flow_cache).
"""
import argparse
import concurrent.futures
import json
import os
import pathlib
import subprocess

HERE = pathlib.Path(__file__).resolve().parent.parent
FILM_OFF = ["forces.lubrication=false", "forces.van_der_waals=false", "forces.double_layer=false",
            "forces.hydrophobic=false"]


def run(a, re, surface):
    out = pathlib.Path(a.out) / f"{surface}_re{re:g}"
    if not (out / "efficiency.json").exists():
        sets = ['flow.model="computed"', f"bubble.rise_velocity_mm_s={re}",
                f"particle.density_kg_m3={a.density_kg_m3}", "liquid.gravity_m_s2=0",
                f'bubble.surface="{surface}"', "efficiency.collision_gap_nm=1",
                "efficiency.samples=1", "particle.diameter_um=20"] + FILM_OFF + a.set
        cmd = [a.bin, "efficiency", str(HERE / "experiments" / "efficiency.toml"), "--out", str(out)]
        for s in sets:
            cmd += ["--set", s]
        env = dict(os.environ)
        env.setdefault("BUBBLEDEM_FLOW_CACHE", str(pathlib.Path(a.out) / "flow_cache"))
        subprocess.run(cmd, check=True, env=env, capture_output=True)
    return json.loads((out / "efficiency.json").read_text())


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default=str(HERE / "build" / "bubbledem"))
    ap.add_argument("--out", default=str(HERE / "out" / "flow_interception"))
    ap.add_argument("--density-kg-m3", type=float, default=100)
    ap.add_argument("--re", nargs="+", type=float, default=[20, 50, 100, 200, 400])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args()
    cases = [(re, s) for re in a.re for s in ("immobile", "mobile")]
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        res = dict(zip(cases, pool.map(lambda c: run(a, *c), cases)))
    print("| Re | E_c immobile | Weber–Paddock | error | Yoon–Luttrell | E_c mobile | potential f(1 + a) |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for re in a.re:
        im, mo = res[(re, "immobile")], res[(re, "mobile")]
        wp = im["correlations"]["weber_paddock"]
        ratio = im["particle_radius_um"] / im["bubble_radius_um"]
        r = 1 + ratio
        f_pot = r * r - 1 / r
        err = f"{(im['collision_efficiency'] / wp - 1) * 100:+.1f} %".replace("-", "−")
        print(f"| {re:g} | {im['collision_efficiency']:.4g} | {wp:.4g} | {err} | "
              f"{im['correlations']['yoon_luttrell']:.4g} | {mo['collision_efficiency']:.4g} | "
              f"{f_pot:.5f} |")


if __name__ == "__main__":
    main()
