#!/usr/bin/env python3
"""The bifurcation diagram of capsize bifurcation --out DIR: roll at each wave passage.

Usage: plot_bifurcation.py --dir DIR --png bifurcation.png

DIR holds poincare.csv (one row per wave passage of every orbit: family, the parameter, passage,
the state, stable) and metadata.json. Each family is a colour; stable passages are filled, unstable
ones open. A second panel shows the surge speed u at the passages.
"""
import argparse
import math
import os

import plot_common


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--dir", required=True)
    parser.add_argument("--png", required=True)
    args = parser.parse_args()
    plt = plot_common.import_pyplot()
    meta = plot_common.read_json(os.path.join(args.dir, "metadata.json"))
    section = plot_common.read_csv(os.path.join(args.dir, "poincare.csv"))
    inputs = meta["inputs"]
    name = inputs["param"]
    fig, (ax_roll, ax_u) = plt.subplots(2, 1, figsize=(7.5, 6.5), dpi=150, sharex=True)
    colours = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"]
    families = sorted(set(int(f) for f in section["family"]))
    for f in families:
        colour = colours[f % len(colours)]
        for stable in (1, 0):
            xs = [section[name][i] for i in range(len(section["family"]))
                  if int(section["family"][i]) == f and int(section["stable"][i]) == stable]
            rolls = [math.degrees(section["phi"][i]) for i in range(len(section["family"]))
                     if int(section["family"][i]) == f and int(section["stable"][i]) == stable]
            us = [section["u"][i] for i in range(len(section["family"]))
                  if int(section["family"][i]) == f and int(section["stable"][i]) == stable]
            if not xs:
                continue
            label = f"family {f} ({'stable' if stable else 'unstable'})"
            face = colour if stable else "none"
            ax_roll.scatter(xs, rolls, s=10, facecolors=face, edgecolors=colour, label=label)
            ax_u.scatter(xs, us, s=10, facecolors=face, edgecolors=colour)
    ax_roll.set_ylabel("roll at each wave passage [deg]")
    ax_u.set_ylabel("u at each wave passage [m/s]")
    unit = {"wave-height": "H [m]", "steepness": "H/lambda", "heading": "chi_c [deg]"}[name]
    ax_u.set_xlabel(unit)
    ax_roll.legend(fontsize=7)
    ax_roll.set_title(f"{inputs['ship']}: overtaken motion, Fn {inputs['fn']}, "
                      f"lambda/L {inputs['lambda_over_l']}", fontsize=9)
    for ax in (ax_roll, ax_u):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.png)


if __name__ == "__main__":
    main()
