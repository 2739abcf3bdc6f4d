#!/usr/bin/env python3
"""Main signals of a 4-DOF or 6-DOF run (capsize simulate SHIP --model 4dof|6dof --out DIR).

Usage: plot_four_dof.py --csv timeseries.csv --meta metadata.json --png timeseries.png

Five panels against time: position on the wave xi_G/lambda, surge speed u over the celerity c,
heading chi with the autopilot course, roll phi, rudder delta (degrees); for a 6-DOF run also
heave z (depth of G) and trim theta. The outcome in the title.
"""
import argparse
import math
import sys

import plot_common


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--csv", required=True)
    parser.add_argument("--meta", required=True)
    parser.add_argument("--png", required=True)
    args = parser.parse_args()
    plt = plot_common.import_pyplot()

    data = plot_common.read_csv(args.csv)
    meta = plot_common.read_json(args.meta)
    inputs, results = meta["inputs"], meta["results"]
    t = data["t"]
    deg = 180.0 / math.pi
    c = results["celerity"]
    panels = [
        ("xi_G / lambda", data["xi_over_lambda"], None),
        ("u / c", [u / c for u in data["u"]], 1.0),
        ("chi [deg]", [x * deg for x in data["chi"]], inputs["heading_deg"]),
        ("phi [deg]", [x * deg for x in data["phi"]], 0.0),
        ("delta [deg]", [x * deg for x in data["delta"]], 0.0),
    ]
    if "z" in data and "theta" in data:
        panels.append(("z [m]", data["z"], None))
        panels.append(("theta [deg]", [x * deg for x in data["theta"]], None))
    fig, axes = plt.subplots(len(panels), 1, figsize=(7.5, 1.8 * len(panels)), dpi=120, sharex=True)
    for ax, (label, ys, ref) in zip(axes, panels):
        ax.plot(t, ys, lw=1.0)
        if ref is not None:
            ax.axhline(ref, color="grey", lw=0.8, ls="--")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("t [s]")
    title = (f"{inputs['ship']}: Fn {inputs['fn']}, chi_c {inputs['heading_deg']} deg, "
             f"lambda/L {inputs['lambda_over_l']}, H/lambda {inputs['steepness']}: "
             f"{results['outcome']}")
    axes[0].set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(args.png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
