#!/usr/bin/env python3
"""Bifurcation diagram of a continued branch: parameter against a state component (or the max
norm of the state); stable parts solid, unstable parts dashed, special points marked and labelled
with their AUTO-style labels (LP fold, HB Hopf, BP branch point, UZ user event).

Usage: plot_branch.py --branch branch.csv --special special_points.csv --meta metadata.json
                      --png bifurcation_diagram.png
The metadata names the horizontal (plot.x, a parameter) and vertical (plot.y) quantities.
"""
import argparse
import sys

import plot_common

MARKERS = {"LP": ("o", "tab:red"), "HB": ("s", "tab:purple"), "BP": ("^", "tab:green"),
           "UZ": ("D", "tab:orange"), "CP": ("*", "black"), "BT": ("P", "black"),
           "ZH": ("X", "black"), "NS": ("v", "tab:gray"), "LPC": ("o", "tab:red"),
           "PD": ("d", "tab:brown"), "TR": ("h", "tab:cyan")}


def vertical(columns, names, y):
    if y != "norm":
        return columns[y], y
    rows = len(columns[names[0]])
    return [max(abs(columns[n][i]) for n in names) for i in range(rows)], r"$\|x\|_\infty$"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--branch", required=True)
    parser.add_argument("--special", required=True)
    parser.add_argument("--meta", required=True)
    parser.add_argument("--png", required=True)
    args = parser.parse_args()
    plt = plot_common.import_pyplot()

    meta = plot_common.read_json(args.meta)
    branch = plot_common.read_csv(args.branch)
    special = plot_common.read_csv(args.special)
    names = meta["branch"]["state_names"]
    xname, yname = meta["plot"]["x"], meta["plot"]["y"]
    x = branch[xname]
    y, ylabel = vertical(branch, names, yname)
    stable = branch.get("stable", [float("nan")] * len(x))

    fig, ax = plt.subplots(figsize=(7.0, 4.8), dpi=150)
    drawn = set()
    start = 0
    for i in range(1, len(x) + 1):  # one line per run of equal stability
        if i < len(x) and str(stable[i]) == str(stable[start]):
            continue
        end = min(i + 1, len(x))  # overlap one point so the runs join
        s = stable[start]
        style = {"1.0": ("-", "tab:blue", "stable"), "0.0": ("--", "tab:blue", "unstable")}.get(
            str(s), ("-", "tab:gray", "stability not computed"))
        ax.plot(x[start:end], y[start:end], ls=style[0], color=style[1], lw=1.5,
                label=None if style[2] in drawn else style[2])
        drawn.add(style[2])
        start = i
    if special:
        sy, _ = vertical(special, names, yname)
        for i, label in enumerate(special.get("label", [])):
            marker, colour = MARKERS.get(label, ("o", "black"))
            ax.plot(special[xname][i], sy[i], marker=marker, color=colour, ms=6, ls="none",
                    label=None if label in drawn else f"{label} {special['type'][i]}")
            drawn.add(label)
            ax.annotate(label, (special[xname][i], sy[i]), textcoords="offset points",
                        xytext=(5, 5), fontsize=8)
    plot = meta["plot"]
    ax.set_xlabel(plot.get("x_label", xname))
    ax.set_ylabel(plot.get("y_label", ylabel))
    model = meta["branch"].get("model", "")
    ax.set_title(plot.get("title", f"{model}: equilibria continued in {xname}"), fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(args.png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
