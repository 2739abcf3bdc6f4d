#!/usr/bin/env python3
"""The exact surf-riding threshold beside the Melnikov approximation (capsize surf-riding
--method both --out DIR).

Usage: plot_surf_riding_compare.py --csv surf_riding_threshold.csv --meta metadata.json
                                   --png chart.png

A grid gives two maps over (lambda/L, H/lambda): the exact Fn_cr with the Melnikov iso-lines
dashed over it, and the difference exact - Melnikov. A single wavelength or steepness gives
both thresholds as lines and their difference on a second axis.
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
    import numpy as np

    data = plot_common.read_csv(args.csv)
    meta = plot_common.read_json(args.meta)
    inputs = meta.get("inputs", {})
    ship = inputs.get("ship", "ship")
    r = np.array(data["lambda_over_l"])
    s = np.array(data["steepness"])
    exact = np.array(data["fn_cr_exact"])
    mel = np.array(data["fn_cr"])
    diff = np.array(data["difference"])
    rs, ss = np.unique(r), np.unique(s)
    title = f"Surf-riding threshold, exact (heteroclinic) and Melnikov — {ship}"

    if len(rs) > 1 and len(ss) > 1:
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(12.0, 5.0), dpi=150)
        ir, js = np.searchsorted(rs, r), np.searchsorted(ss, s)

        def grid(v):
            g = np.full((len(ss), len(rs)), np.nan)
            g[js, ir] = v
            return g

        ge, gm, gd = grid(exact), grid(mel), grid(diff)
        f1 = a1.contourf(rs, ss, ge, levels=20, cmap="viridis")
        fig.colorbar(f1, ax=a1, pad=0.02).set_label("exact $Fn_{cr}$  [-]")
        levels = np.unique(np.round(np.nanquantile(gm, np.linspace(0.05, 0.95, 7)), 3))
        if np.isfinite(gm).any() and len(levels) > 1:
            lines = a1.contour(rs, ss, gm, levels=levels, colors="white", linestyles="--",
                               linewidths=0.8)
            a1.clabel(lines, fmt="%.3f", fontsize=7)
        a1.set_title("exact $Fn_{cr}$ (Melnikov iso-lines dashed)", fontsize=9)
        f2 = a2.contourf(rs, ss, gd, levels=20, cmap="coolwarm")
        fig.colorbar(f2, ax=a2, pad=0.02).set_label("exact - Melnikov  [-]")
        a2.set_title("difference", fontsize=9)
        for a in (a1, a2):
            a.set_xlabel(r"wavelength to ship length ratio $\lambda/L$  [-]")
            a.set_ylabel(r"wave steepness $H/\lambda$  [-]")
    else:
        fig, a1 = plt.subplots(figsize=(7.5, 5.0), dpi=150)
        if len(rs) > 1:
            x, xlabel = r, r"wavelength to ship length ratio $\lambda/L$  [-]"
        else:
            x, xlabel = s, r"wave steepness $H/\lambda$  [-]"
        order = np.argsort(x)
        a1.plot(x[order], exact[order], color="tab:blue", lw=1.6, label="exact $Fn_{cr}$")
        a1.plot(x[order], mel[order], color="tab:orange", lw=1.2, ls="--",
                label="Melnikov $Fn_{cr}$")
        a1.set_xlabel(xlabel)
        a1.set_ylabel("Froude number  [-]")
        a1.grid(True, alpha=0.3)
        a2 = a1.twinx()
        a2.plot(x[order], diff[order], color="tab:gray", lw=0.8, label="difference")
        a2.set_ylabel("exact - Melnikov  [-]")
        h1, l1 = a1.get_legend_handles_labels()
        h2, l2 = a2.get_legend_handles_labels()
        a1.legend(h1 + h2, l1 + l2, loc="best", fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(args.png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
