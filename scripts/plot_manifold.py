#!/usr/bin/env python3
"""Projection of a one-dimensional invariant manifold (capsize manifold --out DIR).

Usage: plot_manifold.py --csv manifold.csv --meta metadata.json --png manifold.png

Each branch (seeded along +v or -v) is drawn in the plane of the metadata's plot.x, plot.y
state components, the saddle marked, the branch's end marked with its fate.
"""
import argparse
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
    results = meta["results"]
    xname, yname = meta["plot"]["x"], meta["plot"]["y"]
    names = results["state_names"]
    ix, iy = names.index(xname), names.index(yname)

    fig, ax = plt.subplots(figsize=(7.0, 5.0), dpi=150)
    colours = {1.0: "tab:blue", -1.0: "tab:orange"}
    for info in results["branches"]:
        o = float(info["orientation"])
        xs = [x for b, x in zip(data["branch"], data[xname]) if b == o]
        ys = [y for b, y in zip(data["branch"], data[yname]) if b == o]
        ax.plot(xs, ys, color=colours.get(o, "black"), lw=1.2,
                label=f"branch {'+' if o > 0 else '-'}v: {info['fate']}")
        end = info["end_state"]
        ax.plot(end[ix], end[iy], "o", color=colours.get(o, "black"), ms=4)
    saddle = results["saddle"]
    ax.plot(saddle[ix], saddle[iy], "kx", ms=8, label="saddle")
    kind = results.get("kind", "unstable")
    ax.set_xlabel(xname)
    ax.set_ylabel(yname)
    ax.set_title(f"{results['model']}: {kind} manifold, eigenvalue {results['eigenvalue']:.4g}",
                 fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(args.png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
