#!/usr/bin/python3
"""Pareto fronts and speed-up curves from a sweep table (scripts/sweep.py).

Usage: scripts/plot_sweep.py TABLE.csv [--out DIR] [--area-column C] [--energy-column C]

Writes PNGs to DIR (default: TABLE_plots beside the table), one panel per scene:
  pareto_ms_mb.png     build time against DRAM traffic (read + written)
  pareto_ms_pxs.png    build time against P x S (partitioning units in all subtree builders)
  pareto_ms_mm2.png, pareto_ms_mj.png, pareto_mb_ms.png
                       when the table has area and energy columns (area*mm2, energy*mj)
  speedup_KEY.png      for every configuration key the sweep varies (keys varied
                       together, like S = R in Fig. 3, are one curve): the speed-up
                       over its smallest value, each combination of the other keys a
                       thin line, their median a thick one, linear scaling dashed
and prints the front points and the speed-ups as markdown.
Only rows with status ok are plotted.
"""
import argparse
import csv
import math
import os
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

# Columns that are not configuration keys (everything else before the results is one).
NON_CONFIG = {"point", "scene", "status", "exit_code", "message", "triangles", "cycles", "ms", "mb_read",
              "mb_written", "mb_total", "footprint_mb", "sah_percent_of_sweep", "host_seconds"}


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def load(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"plot_sweep: {path}: cannot open ({e.strerror})")
    if rows and not {"scene", "status", "ms"} <= set(rows[0]):
        sys.exit(f"plot_sweep: {path}: not a sweep table (no scene, status, ms columns)")
    return [r for r in rows if r["status"] == "ok" and number(r["ms"]) is not None]


def pareto_front(points):
    """The points no other point beats on both coordinates (both minimised),
    in increasing x; of equal points the first."""
    front, best_y = [], math.inf
    for p in sorted(points, key=lambda p: (p[0], p[1])):
        if p[1] < best_y:
            front.append(p)
            best_y = p[1]
    return front


def config_columns(rows):
    cols = [c for c in rows[0] if c not in NON_CONFIG and not c.startswith(("area", "energy", "stat."))]
    return [c for c in cols if len({r[c] for r in rows}) > 1]


def axes_of(rows, varied):
    """Varied keys grouped into axes: keys whose values determine each other
    (S and R in a Fig. 3 sweep) form one axis."""
    axes = []
    for c in varied:
        for axis in axes:
            pairs = {(r[axis[0]], r[c]) for r in rows}
            if len(pairs) == len({a for a, _ in pairs}) == len({b for _, b in pairs}):
                axis.append(c)
                break
        else:
            axes.append([c])
    return [symbol_order(a) for a in axes if all(number(r[a[0]]) is not None for r in rows)]


# The paper's names for the instantiation's parameters, in the order they are named.
SYMBOLS = {"upper.subtree_builders": "S", "upper.ram_pairs": "R", "subtree.partitioning_units": "P",
           "subtree.threads": "T", "subtree.buffer_capacity": "buffer"}


def short(key):
    return SYMBOLS.get(key, key.split(".")[-1])


def symbol_order(keys):
    order = list(SYMBOLS)
    return sorted(keys, key=lambda k: (order.index(k) if k in order else len(order), k))


def label_of(row, varied):
    return " ".join(f"{short(k)}={row[k]}" for k in varied)


def save(fig, path):
    """Under a temporary name, then renamed: no half-written PNG."""
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=90)
    plt.close(fig)
    os.replace(tmp, path)


def scatter_fronts(rows, scenes, varied, x_of, y_of, xlabel, ylabel, title, path, log_x=False):
    fig, panels = plt.subplots(1, len(scenes), figsize=(5.2 * len(scenes), 4.2), squeeze=False)
    report = []
    for ax, scene in zip(panels[0], scenes):
        pts = [(x_of(r), y_of(r), r) for r in rows if r["scene"] == scene]
        pts = [p for p in pts if p[0] is not None and p[1] is not None]
        if not pts:
            continue
        ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=14, color="0.6", label="points")
        front = pareto_front(pts)
        ax.plot([p[0] for p in front], [p[1] for p in front], "o-", color="tab:red", ms=5, label="Pareto front")
        if len(front) <= 8:
            for x, y, r in front:
                ax.annotate(label_of(r, varied), (x, y), fontsize=6, xytext=(4, 3), textcoords="offset points")
        ax.set_title(f"{scene} ({len(pts)} points)", fontsize=9)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        if log_x:
            ax.set_xscale("log", base=2)
            ax.xaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:g}"))
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
        report.append((scene, front))
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    save(fig, path)
    return report


def speedups(rows, scenes, axis, others):
    """Per scene: {value: [speed-up of each combination of the other axes]}."""
    key = axis[0]
    out = {}
    for scene in scenes:
        groups = {}
        for r in rows:
            if r["scene"] == scene:
                groups.setdefault(tuple(r[c] for a in others for c in a), []).append(r)
        curves = []
        for members in groups.values():
            by_value = {number(r[key]): number(r["ms"]) for r in members}
            if len(by_value) < 2:
                continue
            lo = min(by_value)
            curves.append({v: by_value[lo] / ms for v, ms in by_value.items() if ms > 0})
        if curves:
            out[scene] = curves
    return out


def plot_speedup(rows, scenes, axis, axes, path):
    others = [a for a in axes if a is not axis]
    per_scene = speedups(rows, scenes, axis, others)
    if not per_scene:
        return None
    fig, ax = plt.subplots(figsize=(5.6, 4.2))
    values = sorted({v for curves in per_scene.values() for c in curves for v in c})
    lines = []
    for i, (scene, curves) in enumerate(per_scene.items()):
        colour = f"C{i}"
        if len(curves) > 1:
            for c in curves:
                vs = sorted(c)
                ax.plot(vs, [c[v] for v in vs], color=colour, alpha=0.15, lw=0.8)
        med = {v: statistics.median(c[v] for c in curves if v in c) for v in values if any(v in c for c in curves)}
        vs = sorted(med)
        ax.plot(vs, [med[v] for v in vs], "o-", color=colour, lw=2,
                label=scene + (f" (median of {len(curves)})" if len(curves) > 1 else ""))
        lines.append((scene, med))
    ax.plot(values, [v / values[0] for v in values], "--", color="0.4", label="linear")
    name = " = ".join(short(k) for k in axis)
    ax.set_xlabel(name)
    ax.set_ylabel(f"speed-up over {name} = {values[0]:g}")
    if all(v > 0 and math.log2(v).is_integer() for v in values):
        ax.set_xscale("log", base=2)
        ax.set_yscale("log", base=2)
        ax.set_xticks(values, [f"{v:g}" for v in values])
        top = max(max(med.values()) for _, med in lines)
        ticks = [2.0 ** k for k in range(0, int(math.log2(max(values[-1] / values[0], top))) + 2)]
        ax.set_yticks(ticks, [f"{t:g}" for t in ticks])
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title(f"speed-up with {name}", fontsize=10)
    fig.tight_layout()
    save(fig, path)
    return name, values, lines


def pick_column(columns, prefix, suffix, given):
    if given:
        if given not in columns:
            sys.exit(f"plot_sweep: no column {given} in the table")
        return given
    found = [c for c in columns if c.lower().startswith(prefix) and c.lower().endswith(suffix)]
    total = [c for c in found if "total" in c.lower()]
    return (total or found or [None])[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("table")
    ap.add_argument("--out", help="folder of the PNGs (default: TABLE_plots beside the table)")
    ap.add_argument("--area-column", help="the area column in mm2 (default: the first area*mm2, a total preferred)")
    ap.add_argument("--energy-column", help="the energy column in mJ (default: the first energy*mj, a total preferred)")
    a = ap.parse_args()
    rows = load(a.table)
    if not rows:
        sys.exit(f"plot_sweep: {a.table}: no point with status ok")
    out = a.out or os.path.splitext(a.table)[0] + "_plots"
    os.makedirs(out, exist_ok=True)
    scenes = list(dict.fromkeys(r["scene"] for r in rows))
    varied = symbol_order(config_columns(rows))
    axes = axes_of(rows, varied)
    ms = lambda r: number(r["ms"])  # noqa: E731
    mb = lambda r: number(r.get("mb_total"))  # noqa: E731

    def pxs(r):
        p, s = number(r.get("subtree.partitioning_units")), number(r.get("upper.subtree_builders"))
        return p * s if p is not None and s is not None else None

    made = []
    fronts = []
    fronts.append(("ms against MB", scatter_fronts(rows, scenes, varied, mb, ms, "DRAM traffic (MB)", "build time (ms)",
                                                    "build time against DRAM traffic", os.path.join(out, "pareto_ms_mb.png"))))
    made.append("pareto_ms_mb.png")
    fronts.append(("ms against P x S", scatter_fronts(rows, scenes, varied, pxs, ms, "P x S (partitioning units)",
                                                       "build time (ms)", "build time against P x S",
                                                       os.path.join(out, "pareto_ms_pxs.png"), log_x=True)))
    made.append("pareto_ms_pxs.png")
    columns = list(rows[0])
    area = pick_column(columns, "area", "mm2", a.area_column)
    energy = pick_column(columns, "energy", "mj", a.energy_column)
    if area:
        fronts.append(("ms against mm2", scatter_fronts(rows, scenes, varied, lambda r: number(r[area]), ms,
                                                         f"{area} (mm2)", "build time (ms)", "build time against area",
                                                         os.path.join(out, "pareto_ms_mm2.png"))))
        made.append("pareto_ms_mm2.png")
    if energy:
        fronts.append(("ms against mJ", scatter_fronts(rows, scenes, varied, lambda r: number(r[energy]), ms,
                                                        f"{energy} (mJ)", "build time (ms)", "build time against energy",
                                                        os.path.join(out, "pareto_ms_mj.png"))))
        made.append("pareto_ms_mj.png")
    if area and energy:
        fronts.append(("MB against ms", scatter_fronts(rows, scenes, varied, ms, mb, "build time (ms)",
                                                        "DRAM traffic (MB)", "DRAM traffic against build time",
                                                        os.path.join(out, "pareto_mb_ms.png"))))
        made.append("pareto_mb_ms.png")
    curves = []
    for axis in axes:
        name = "_".join(short(k) for k in axis)
        c = plot_speedup(rows, scenes, axis, axes, os.path.join(out, f"speedup_{name}.png"))
        if c:
            curves.append(c)
            made.append(f"speedup_{name}.png")

    for title, per_scene in fronts:
        print(f"## Pareto front, {title}\n")
        for scene, front in per_scene:
            print(f"- {scene}: " + "; ".join(f"{label_of(r, varied) or 'the point'} ({x:.4g}, {y:.4g})" for x, y, r in front))
        print()
    for name, values, lines in curves:
        print(f"## Speed-up with {name}\n")
        print("| scene | " + " | ".join(f"{v:g}" for v in values) + " |")
        print("|---|" + "---:|" * len(values))
        for scene, med in lines:
            print(f"| {scene} | " + " | ".join(f"{med[v]:.2f}x" if v in med else "" for v in values) + " |")
        print()
    print(f"plot_sweep: {len(made)} plots in {out}: {', '.join(made)}", file=sys.stderr)


if __name__ == "__main__":
    main()
