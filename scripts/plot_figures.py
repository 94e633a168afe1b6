#!/usr/bin/env python3
"""Draws octamp's batch figures from the CSV tables `octamp run` and `octamp timing` write.

  plot_figures.py curves OUTDIR LABEL=per_problem.csv [LABEL=per_problem.csv ...]
      fig3_acs.png (accumulated action contexts per problem, mean ± std over runs, paper Fig. 3)
      fig4_demo_ratio.png (share of actions that asked for a demonstration, paper Fig. 4; a
      problem index where no run executed an action has no ratio and is left out of the curve)
  plot_figures.py planning OUT.png fig7_plans.csv
      planning time against plan length for every plan (paper Fig. 7)
  plot_figures.py disturbances OUT.png disturbances.csv
      plans without failure and problems solved against the size of the slide, one curve per
      key mode and handling (octamp disturb)

The numbers come from octamp (per_problem.csv holds the means and deviations); this script
only draws them. Exit code 3 when matplotlib is missing, so octamp can say so clearly.
"""
import csv
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    if not os.environ.get("OCTAMP_PLOT_QUIET_WITHOUT_MATPLOTLIB"):
        sys.stderr.write("matplotlib is not installed (Debian: apt install python3-matplotlib)\n")
    sys.exit(3)


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def curves(outdir, series):
    figs = {
        "fig3_acs.png": ("acs_mean", "acs_std", "accumulated action contexts"),
        "fig4_demo_ratio.png": ("demo_ratio_mean", "demo_ratio_std", "actions that asked for a demonstration"),
    }
    for name, (mean_key, std_key, ylabel) in figs.items():
        fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=120)
        for label, path in series:
            rows = [r for r in read(path) if r[mean_key] != ""]  # an empty field: no value there
            x = [int(r["problem"]) for r in rows]
            m = [float(r[mean_key]) for r in rows]
            s = [float(r[std_key]) for r in rows]
            line, = ax.plot(x, m, label=label, linewidth=1.6)
            low = [a - b for a, b in zip(m, s)]
            if name.startswith("fig4"):
                low = [max(0.0, v) for v in low]  # a ratio is never negative
            ax.fill_between(x, low, [a + b for a, b in zip(m, s)],
                            color=line.get_color(), alpha=0.2, linewidth=0)
        if name.startswith("fig4"):
            ax.axhline(0.10, color="grey", linestyle=":", linewidth=1, label="10 %")
            ax.set_ylim(0, 1.05)
        ax.set_xlabel("problem")
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        ax.legend()
        fig.tight_layout()
        fig.savefig(f"{outdir}/{name}")
        plt.close(fig)


def planning(out, path):
    rows = read(path)
    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=120)
    for task in sorted({r["task"] for r in rows}):
        pts = [(int(r["length"]), float(r["plan_ms"])) for r in rows if r["task"] == task]
        ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=10, alpha=0.5, label=task)
    ax.set_xlabel("plan length (actions)")
    ax.set_ylabel("planning time (ms)")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def disturbances(out, path):
    rows = read(path)
    fig, axes = plt.subplots(1, 2, figsize=(10.0, 4.0), dpi=120, sharey=True)
    panels = [("without_failure", "plans without failure (%)"), ("solved", "problems solved (%)")]
    keys = []
    for r in rows:
        if (r["mode"], r["handling"]) not in keys:
            keys.append((r["mode"], r["handling"]))
    # a handling keeps its colour in both modes; the mode is the line's style
    handlings = list(dict.fromkeys(h for _, h in keys))
    colour = {h: f"C{i}" for i, h in enumerate(handlings)}
    for ax, (column, ylabel) in zip(axes, panels):
        for mode, handling in keys:
            pts = sorted((float(r["size_m"]) * 100.0, 100.0 * int(r[column]) / int(r["problems"]))
                         for r in rows if r["mode"] == mode and r["handling"] == handling and int(r["problems"]) > 0)
            ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o" if mode == "ac" else "s", linewidth=1.6,
                    color=colour[handling], linestyle="-" if mode == "ac" else "--", label=f"{mode}, {handling}")
        ax.set_xlabel("object's top knocked by (cm)" if rows and rows[0]["kind"] == "knock" else "object slid by (cm)")
        ax.set_ylabel(ylabel)
        ax.set_ylim(0, 105)
        ax.grid(alpha=0.3)
    axes[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def main(argv):
    if len(argv) >= 3 and argv[0] == "curves":
        curves(argv[1], [a.split("=", 1) for a in argv[2:]])
    elif len(argv) == 3 and argv[0] == "planning":
        planning(argv[1], argv[2])
    elif len(argv) == 3 and argv[0] == "disturbances":
        disturbances(argv[1], argv[2])
    else:
        sys.stderr.write(__doc__)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
