#!/usr/bin/env python3
"""Chart of the surf-riding threshold Fn_cr over the wave grid (lambda/L, H/lambda).

Usage: plot_surf_riding.py --csv surf_riding_threshold.csv --meta metadata.json --png chart.png

A grid gives a filled contour map of the critical nominal Froude number with labelled iso-lines,
the SGISC Level-1 line Fn = 0.3 and, on the top axis, the celerity Froude number of the wave
c/sqrt(gL) = sqrt(lambda/(2 pi L)). A single wavelength or steepness gives a line chart.
"""
import argparse
import math
import sys

import plot_common

LEVEL1_FN = 0.3  # SGISC surf-riding Level 1: not vulnerable if Fn <= 0.3 (MSC.1/Circ.1627 2.6)
BREAKING = 1.0 / 7.0  # deep-water breaking limit of H/lambda; the SGISC grid runs to 0.15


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
    length = inputs.get("length_m")
    method = inputs.get("method", "melnikov")
    field = next(f for f in ("fn_cr", "fn_cr_exact", "fn_existence") if f in data)
    label = {"fn_cr": "critical nominal Froude number $Fn_{cr}$",
             "fn_cr_exact": "critical nominal Froude number $Fn_{cr}$",
             "fn_existence": "nominal Froude number where surf-riding equilibria appear"}[field]

    r = np.array(data["lambda_over_l"])
    s = np.array(data["steepness"])
    fn = np.array(data[field])
    rs, ss = np.unique(r), np.unique(s)
    title = {"melnikov": "Surf-riding threshold (Melnikov, SGISC Level 2)",
             "exact": "Surf-riding threshold (exact: heteroclinic connection)",
             "simulation": "Surf-riding threshold (time-domain simulations, bisection)",
             "existence": "Existence of surf-riding equilibria"}.get(method, method)
    title += f" — {ship}"
    if length:
        title += f", $L_{{bp}}$ = {length:g} m"

    fig, ax = plt.subplots(figsize=(8.0, 5.6), dpi=150)
    if len(rs) > 1 and len(ss) > 1:
        grid = np.full((len(ss), len(rs)), np.nan)
        ir = np.searchsorted(rs, r)
        js = np.searchsorted(ss, s)
        grid[js, ir] = fn
        finite = grid[np.isfinite(grid)]
        lo, hi = (finite.min(), finite.max()) if finite.size else (0.0, 1.0)
        step = 0.02 if hi - lo < 0.4 else 0.05
        levels = np.arange(math.floor(lo / step) * step, hi + step, step)
        filled = ax.contourf(rs, ss, grid, levels=levels, cmap="viridis", extend="neither")
        lines = ax.contour(rs, ss, grid, levels=levels[::2], colors="white", linewidths=0.6,
                           alpha=0.8)
        ax.clabel(lines, fmt="%.2f", fontsize=7, inline=True)
        bar = fig.colorbar(filled, ax=ax, pad=0.02)
        bar.set_label(label + "  [-]")
        if lo < LEVEL1_FN < hi:
            ax.contour(rs, ss, grid, levels=[LEVEL1_FN], colors="red", linewidths=1.8,
                       linestyles="--")
            from matplotlib.lines import Line2D
            ax.legend([Line2D([], [], color="red", ls="--", lw=1.8)],
                      [f"{'Fn' if field == 'fn_existence' else '$Fn_{cr}$'} = 0.3: SGISC Level 1 criterion"],
                      loc="center right", fontsize=8, framealpha=0.85)
        if ss.max() >= BREAKING:
            ax.axhspan(BREAKING, ss.max(), facecolor="none", edgecolor="white", hatch="///",
                       linewidth=0.0, alpha=0.7)
            ax.axhline(BREAKING, color="white", lw=0.8, ls=":")
            ax.text(rs.max(), BREAKING, "breaking limit H/λ = 1/7 ", color="white", fontsize=7,
                    ha="right", va="bottom")
        ax.set_xlabel(r"wavelength to ship length ratio $\lambda/L$  [-]")
        ax.set_ylabel(r"wave steepness $H/\lambda$  [-]")
        top = ax.secondary_xaxis("top", functions=(lambda x: np.sqrt(np.maximum(x, 0) / (2 * np.pi)),
                                                   lambda f: 2 * np.pi * f * f))
        top.set_xlabel(r"wave celerity Froude number $c/\sqrt{gL}$  [-]")
        note = {"fn_cr": "Melnikov threshold: above $Fn_{cr}$ the ship surf-rides from every "
                         "initial state (uncoupled surge, regular following waves)",
                "fn_cr_exact": "above $Fn_{cr}$ the ship surf-rides from every initial state "
                               "(uncoupled surge, regular following waves)",
                "fn_existence": "fold of the surge equilibria: above it surf-riding equilibria "
                                "exist (uncoupled surge, regular following waves)"}[field]
        fig.text(0.01, 0.01, note, fontsize=7, color="0.3", va="bottom")
    else:
        if len(rs) > 1:
            x, xlabel, fixed = r, r"wavelength to ship length ratio $\lambda/L$  [-]", \
                f"H/λ = {ss[0]:g}"
        else:
            x, xlabel, fixed = s, r"wave steepness $H/\lambda$  [-]", f"λ/L = {rs[0]:g}"
        order = np.argsort(x)
        ax.plot(x[order], fn[order], color="tab:blue", lw=1.6, label=label)
        ax.axhline(LEVEL1_FN, color="red", ls="--", lw=1.2, label="SGISC Level 1: Fn = 0.3")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("Froude number  [-]")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
        title += f", {fixed}"
    ax.set_title(title, fontsize=10, pad=8)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(args.png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
