#!/usr/bin/python3
"""E_c, E_a, E against d_p/d_b (docs/flow.md): runs `bubbledem efficiency` over a grid and
plots it log-log with the correlations beside (Debian python3-matplotlib, Agg backend).

  tools/efficiency_sweep.py run --out DIR [--bin BUBBLEDEM] [--experiment FILE]
        [--shapes S ...] [--dp-um D ...] [--db-mm D ...] [--jobs N] [--set KEY=VALUE ...]
      one `bubbledem efficiency` a case into DIR/<shape>/db_<mm>/dp_<um>/ (a case whose
      efficiency.json exists is skipped, so an interrupted sweep resumes)
  tools/efficiency_sweep.py plot DIR [--out DIR]
      efficiency.png/.svg: E_c and E against d_p/d_b, a colour a bubble size, a marker a
      shape; Sutherland, Gaudin and Yoon-Luttrell/Weber-Paddock (at each bubble's Re) as lines
  tools/efficiency_sweep.py notes CREEPING_DIR COMPUTED_DIR [--before-creeping MD]
        [--before-computed MD]
      what the two sweeps' tables give, side by side (docs/flow.md's notes)
  tools/efficiency_sweep.py table DIR [--before TABLE.md]
      the cases as a markdown table; with --before (an earlier table of this form, its E_c in
      the fifth column), that E_c beside this one and their ratio

Defaults: experiments/efficiency.toml, the sphere and irregular-a, irregular-f, d_p 10, 20,
40, 75, 150 um, d_b 0.5, 1, 2 mm (45 cases).
"""
import argparse
import concurrent.futures
import json
import pathlib
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent.parent


def case_dir(out, shape, db_mm, dp_um):
    return pathlib.Path(out) / shape / f"db_{db_mm:g}" / f"dp_{dp_um:g}"


def run_case(args, shape, db_mm, dp_um):
    d = case_dir(args.out, shape, db_mm, dp_um)
    if (d / "efficiency.json").exists():
        return f"{d}: done before"
    cmd = [args.bin, "efficiency", args.experiment, "--shape", shape,
           "--set", f"particle.diameter_um={dp_um}", "--set", f"bubble.radius_um={db_mm * 500}",
           "--out", str(d)]
    for s in args.set:
        cmd += ["--set", s]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        return f"{d}: FAILED ({r.returncode}): {r.stderr.strip().splitlines()[-1:]}"
    return f"{d}: {r.stdout.strip().splitlines()[0]}"


def run(args):
    cases = [(s, db, dp) for s in args.shapes for db in args.db_mm for dp in args.dp_um]
    failed = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for line in pool.map(lambda c: run_case(args, *c), cases):
            print(line, flush=True)
            failed += "FAILED" in line
    return 1 if failed else 0


def load(root):
    rows = []
    for f in sorted(pathlib.Path(root).glob("*/db_*/dp_*/efficiency.json")):
        j = json.loads(f.read_text())
        j["ratio"] = j["particle_radius_um"] / j["bubble_radius_um"]
        rows.append(j)
    if not rows:
        sys.exit(f"efficiency_sweep: no */db_*/dp_*/efficiency.json under {root}")
    return rows


def plot(args):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = load(args.dir)
    out = pathlib.Path(args.out or args.dir)
    out.mkdir(parents=True, exist_ok=True)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    bubbles = sorted({r["bubble_radius_um"] for r in rows})
    shapes = sorted({r["shape"] for r in rows})
    colours = dict(zip(bubbles, plt.cm.viridis([i / max(1, len(bubbles) - 1) for i in range(len(bubbles))])))
    markers = dict(zip(shapes, "osD^v<>"))
    for ax, key, title in ((axes[0], "collision_efficiency", "collision E_c"),
                           (axes[1], "collection_efficiency", "collection E = E_c E_a")):
        for b in bubbles:
            for s in shapes:
                pts = sorted((r["ratio"], r[key]) for r in rows
                             if r["bubble_radius_um"] == b and r["shape"] == s and r[key] > 0)
                if pts:
                    ax.plot(*zip(*pts), marker=markers[s], ls="-", color=colours[b], ms=5,
                            label=f"{s}, d_b {2 * b / 1000:g} mm")
            bub = sorted(((r["ratio"], r) for r in rows if r["bubble_radius_um"] == b),
                         key=lambda p: p[0])
            x = [p[0] for p in bub]
            if key == "collision_efficiency":
                ax.plot(x, [p[1]["correlations"]["yoon_luttrell"] for p in bub], ":", color=colours[b])
                ax.plot(x, [p[1]["correlations"]["weber_paddock"] for p in bub], "-.", color=colours[b])
        if key == "collision_efficiency":
            x = sorted({r["ratio"] for r in rows})
            ax.plot(x, [3 * a for a in x], "k--", lw=1, label="Sutherland 3a")
            ax.plot(x, [1.5 * a * a for a in x], "k:", lw=1, label="Gaudin 1.5a^2")
            ax.plot([], [], "k:", label="Yoon-Luttrell (dotted, colour: d_b)")
            ax.plot([], [], "k-.", label="Weber-Paddock (dash-dot)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("d_p / d_b")
        ax.set_title(title)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("efficiency")
    # Beside the plots, not over their points.
    fig.legend(*axes[0].get_legend_handles_labels(), loc="center left", bbox_to_anchor=(1.0, 0.5),
               fontsize=7)
    flows = sorted({r["flow_model"] for r in rows})
    fig.suptitle(f"bubbledem efficiency, flow {', '.join(flows)}")
    fig.tight_layout()
    for fmt in ("png", "svg"):
        fig.savefig(out / f"efficiency.{fmt}", dpi=130, bbox_inches="tight")
    print(f"wrote {out}/efficiency.png and .svg ({len(rows)} cases)")
    return 0


def before_table(path):
    """E_c by (shape, d_b mm, d_p um) from an earlier table's rows."""
    out = {}
    for line in pathlib.Path(path).read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 5 or cells[0] in ("shape", "---"):
            continue
        try:
            out[(cells[0], float(cells[1]), float(cells[2]))] = float(cells[4])
        except ValueError:
            continue
    return out


def table(args):
    rows = load(args.dir)
    before = before_table(args.before) if args.before else None
    head = ["shape", "d_b (mm)", "d_p (µm)", "Re"]
    head += ["E_c before", "E_c", "after/before"] if before is not None else ["E_c"]
    head += ["E_a", "E", "Gaudin", "Yoon–Luttrell", "Weber–Paddock"]
    print("| " + " | ".join(head) + " |")
    print("|" + " --- |" * len(head))
    order = {"sphere": 0}
    rows.sort(key=lambda r: (order.get(r["shape"], 1), r["shape"], r["bubble_radius_um"],
                             r["particle_radius_um"]))
    for r in rows:
        db, dp = 2 * r["bubble_radius_um"] / 1000, 2 * r["particle_radius_um"]
        c = r["correlations"]
        cells = [r["shape"], f"{db:g}", f"{dp:.3g}", f"{r['reynolds']:.0f}"]
        ec = r["collision_efficiency"]
        if before is not None:
            b = before.get((r["shape"], round(db, 6), round(dp, 6)))
            cells += [f"{b:.4g}" if b is not None else "–", f"{ec:.4g}",
                      f"{ec / b:.3f}" if b else "–"]
        else:
            cells += [f"{ec:.4g}"]
        cells += [f"{r['attachment_efficiency']:.3g}", f"{r['collection_efficiency']:.3g}",
                  f"{c['gaudin']:.3g}", f"{c['yoon_luttrell']:.3g}", f"{c['weber_paddock']:.3g}"]
        print("| " + " | ".join(cells) + " |")
    return 0


def span(values, fmt="{:.2g}"):
    values = [v for v in values if v is not None]
    if not values:
        return "–"
    lo, hi = min(values), max(values)
    return fmt.format(lo) if fmt.format(lo) == fmt.format(hi) else f"{fmt.format(lo)}–{fmt.format(hi)}"


def notes(args):
    sweeps = {"creeping": load(args.creeping), "computed": load(args.computed)}
    befores = {"creeping": args.before_creeping, "computed": args.before_computed}
    key = lambda r: (r["shape"], round(2 * r["bubble_radius_um"] / 1000, 6), round(2 * r["particle_radius_um"], 6))
    by = {k: {key(r): r for r in rows} for k, rows in sweeps.items()}
    cols = {}
    for k, rows in sweeps.items():
        d = by[k]
        c = {}
        c["cases"] = str(len(rows))
        c["trajectories a case"] = span([r["trajectories"] for r in rows], "{:d}")
        ratios = [d[key(r)]["collision_efficiency"] / d[("sphere",) + key(r)[1:]]["collision_efficiency"]
                  for r in rows if r["shape"] != "sphere" and ("sphere",) + key(r)[1:] in d]
        c["irregular shapes' E_c against the sphere's (one posture)"] = span(ratios)
        c["E_a at 40 / 75 / 150 µm (8 samples)"] = " / ".join(
            span([r["attachment_efficiency"] for r in rows if key(r)[2] == dp], "{:.3g}") for dp in (40, 75, 150))
        if befores[k]:
            b = before_table(befores[k])
            for lo, hi in ((10, 20), (40, 75), (150, 150)):
                vals = [r["collision_efficiency"] / b[key(r)] for r in rows
                        if lo <= key(r)[2] <= hi and key(r) in b and b[key(r)] > 0]
                c[f"E_c with the liquid's inertia against without, {lo}–{hi} µm" if lo != hi
                  else f"E_c with the liquid's inertia against without, {lo} µm"] = span(vals, "{:.3f}")
        cols[k] = c
    creep, comp = by["creeping"], by["computed"]
    common = [k for k in comp if k in creep]
    small = [creep[k]["collision_efficiency"] / comp[k]["collision_efficiency"] for k in common
             if k[1] in (0.5, 1) and k[2] <= 75]
    cols["computed"]["10–75 µm at d_b = 0.5 and 1 mm: creeping E_c / computed E_c"] = span(small)
    big = [comp[k]["collision_efficiency"] for k in common if k[0] == "sphere" and k[2] == 150]
    cols["computed"]["150 µm sphere: E_c (d_b 0.5–1.5 mm)"] = span(big, "{:.3g}")
    cols["computed"]["150 µm sphere: computed E_c / creeping E_c (d_b 0.5, 1 mm)"] = span(
        [comp[k]["collision_efficiency"] / creep[k]["collision_efficiency"] for k in common
         if k[0] == "sphere" and k[2] == 150])
    rows_out = []
    for c in cols.values():
        rows_out += [r for r in c if r not in rows_out]
    print("| | creeping flow (`\"stokes\"`) | computed flow |")
    print("| --- | --- | --- |")
    for r in rows_out:
        print(f"| {r} | {cols['creeping'].get(r, '')} | {cols['computed'].get(r, '')} |")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="what", required=True)
    r = sub.add_parser("run")
    r.add_argument("--out", required=True)
    r.add_argument("--bin", default=str(HERE / "build" / "bubbledem"))
    r.add_argument("--experiment", default=str(HERE / "experiments" / "efficiency.toml"))
    r.add_argument("--shapes", nargs="+", default=["sphere", "irregular-a", "irregular-f"])
    r.add_argument("--dp-um", nargs="+", type=float, default=[10, 20, 40, 75, 150])
    r.add_argument("--db-mm", nargs="+", type=float, default=[0.5, 1, 2])
    r.add_argument("--jobs", type=int, default=2)
    r.add_argument("--set", action="append", default=[])
    p = sub.add_parser("plot")
    p.add_argument("dir")
    p.add_argument("--out")
    n = sub.add_parser("notes")
    n.add_argument("creeping")
    n.add_argument("computed")
    n.add_argument("--before-creeping")
    n.add_argument("--before-computed")
    t = sub.add_parser("table")
    t.add_argument("dir")
    t.add_argument("--before")
    args = ap.parse_args()
    sys.exit({"run": run, "plot": plot, "table": table, "notes": notes}[args.what](args))


if __name__ == "__main__":
    main()
