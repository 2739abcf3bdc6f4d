#!/usr/bin/env python3
"""Charts of `capsize parametric-roll SHIP --chart --out DIR`.

Usage: plot_parametric_roll.py --kind stability_chart|steady_amplitude|roll_amplitude_map
                               --dir DIR --png chart.png
       plot_parametric_roll.py --kind all --dir DIR      (DIR/<kind>.png for the three kinds)

  stability_chart     upright stability in (w_e/omega, M): Floquet growth rate of the damped
                      Mathieu equation, traced tongue boundaries (Ince-Strutt chart with damping)
  steady_amplitude    steady low-cycle-resonance amplitude against tuning and against M, by
                      averaging and by collocation (exact periodic orbits), with stability
  roll_amplitude_map  averaged steady amplitude over nominal Froude number and heading
"""
import argparse
import math
import os
import sys

import plot_common


def coefficient(meta, key, default=float("nan")):
    for c in meta.get("inputs", {}).get("coefficients", []):
        if c.get("key") == key:
            return c.get("value", default)
    return default


def provenance_note(meta):
    estimated = [c["key"].replace("roll.", "") for c in meta.get("inputs", {}).get("coefficients", [])
                 if c.get("provenance") == "estimated"]
    if not estimated:
        return ""
    return "estimated (not ship data): " + ", ".join(estimated)


def header(meta):
    inputs = meta.get("inputs", {})
    ship = inputs.get("ship", "ship")
    T = coefficient(meta, "roll.roll_period")
    w = coefficient(meta, "roll.natural_frequency")
    alpha = coefficient(meta, "roll.damping")
    return ship, T, w, alpha


def stability_chart(plt, np, directory, meta, png):
    data = plot_common.read_csv(os.path.join(directory, "stability_chart.csv"))
    ratio = np.array(data["frequency_ratio"])
    gm = np.array(data["gm_variation"])
    rate = np.array(data["growth_rate"])
    rs, ms = np.unique(ratio), np.unique(gm)
    grid = np.full((len(ms), len(rs)), np.nan)
    grid[np.searchsorted(ms, gm), np.searchsorted(rs, ratio)] = rate
    ship, T, w, alpha = header(meta)
    # Growth per roll period: exp(sigma T_phi) is the amplification of the roll in one period.
    per_period = grid * T
    masked = np.ma.masked_where(~(per_period > 0), per_period)

    fig, ax = plt.subplots(figsize=(8.6, 5.8), dpi=150)
    ax.set_facecolor("#f4f4f4")
    vmax = float(np.nanpercentile(per_period[per_period > 0], 98)) if np.any(per_period > 0) else 1
    mesh = ax.pcolormesh(rs, ms, masked, cmap="magma_r", shading="auto", vmin=0, vmax=vmax)
    bar = fig.colorbar(mesh, ax=ax, pad=0.02, extend="max")
    bar.set_label(r"roll growth per natural roll period  $\sigma\,T_\phi$  [-]")

    bpath = os.path.join(directory, "stability_boundaries.csv")
    b = plot_common.read_csv(bpath) if os.path.exists(bpath) else {}
    labelled = False
    if b:
        curve = np.array(b["curve"])
        for k in np.unique(curve):
            sel = curve == k
            ax.plot(np.array(b["frequency_ratio"])[sel], np.array(b["gm_variation"])[sel], color="k",
                    lw=1.1, label=None if labelled else "tongue boundary\n(multiplier ±1)")
            labelled = True
    tips = meta.get("results", {}).get("stability_chart", {}).get("tongue_tips", [])
    names = {1: r"$T_e = T_\phi/2$" + " (principal: low cycle resonance)",
             2: r"$T_e = T_\phi$", 3: r"$T_e = 3T_\phi/2$", 4: r"$T_e = 2T_\phi$"}
    for t in tips:
        ax.plot(t["frequency_ratio"], t["gm_variation"], "o", ms=4, mfc="white", mec="k", zorder=5)
        n = t["tongue"]
        if n in names and rs.min() <= t["frequency_ratio"] <= rs.max():
            ax.annotate(names[n], (t["frequency_ratio"], t["gm_variation"]),
                        xytext=(6, -2), textcoords="offset points", ha="left", va="top",
                        fontsize=7, color="0.15")
    thr = 4 * alpha / w if w == w and w > 0 else None
    if thr is not None and rs.min() <= 2.0 <= rs.max():
        ax.plot([2.0], [thr], marker="x", color="tab:blue", ms=7, mew=1.6, ls="none",
                label="averaging threshold\n" + r"$M = 4\alpha/\omega_\phi$", zorder=6)
    ax.set_xlim(rs.min(), rs.max())
    ax.set_ylim(ms.min(), ms.max())
    ax.set_xlabel(r"encounter frequency over natural roll frequency  $\omega_e/\omega_\phi$  [-]")
    ax.set_ylabel(r"GM variation amplitude  $M = \delta GM / GM$  [-]")
    top = ax.secondary_xaxis("top", functions=(lambda x: 1.0 / np.maximum(x, 1e-9),
                                               lambda y: 1.0 / np.maximum(y, 1e-9)))
    ticks = [t for t in (4, 3, 2, 1.5, 1.25, 1, 0.75, 0.6, 0.5, 0.4, 0.33)
             if rs.min() <= 1.0 / t <= rs.max()]
    # Keep ticks at least 0.12 apart on the bottom axis so that the labels never collide.
    kept = []
    for t in ticks:
        if all(abs(1.0 / t - 1.0 / k) > 0.12 * (rs.max() - rs.min()) / 2.6 for k in kept):
            kept.append(t)
    top.set_xticks(kept)
    top.set_xticklabels([f"{t:g}" for t in kept])
    top.set_xlabel(r"encounter period over natural roll period  $T_e/T_\phi$  [-]")
    ax.legend(loc="upper right", bbox_to_anchor=(1.0, 0.55), fontsize=7, framealpha=0.9,
              numpoints=1)
    ax.set_title(f"Stability of the upright state in waves — {ship}, $T_\\phi$ = {T:.3g} s, "
                 f"$\\alpha/\\omega_\\phi$ = {alpha / w:.4f}", fontsize=10, pad=8)
    note = ("damped Mathieu equation (seed 002 eq. 4.1 linearised): shaded = upright unstable; "
            "monodromy by 6th-order Magnus, boundaries by pseudo-arclength")
    fig.text(0.01, 0.005, note, fontsize=6.5, color="0.3", va="bottom")
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    fig.savefig(png)


def steady_amplitude(plt, np, directory, meta, png):
    data = plot_common.read_csv(os.path.join(directory, "steady_amplitude.csv"))
    up = plot_common.read_csv(os.path.join(directory, "upright_stability.csv"))
    ship, T, w, alpha = header(meta)
    M = coefficient(meta, "roll.gm_variation")
    beta = coefficient(meta, "roll.gz_cubic")
    c2 = coefficient(meta, "roll.quadratic_damping")
    fig, axes = plt.subplots(1, 2, figsize=(11.5, 4.9), dpi=150)
    styles = {"averaging": dict(color="tab:blue", lw=1.8),
              "collocation": dict(color="tab:orange", lw=1.3)}
    for ax, panel in zip(axes, ["tuning", "gm_variation"]):
        rows = [i for i, p in enumerate(data.get("panel", [])) if p == panel]
        # Exact upright stability: red band on the axis where the upright state is unstable.
        ui = [i for i, p in enumerate(up.get("panel", [])) if p == panel]
        if ui:
            x = np.array([up["parameter"][i] for i in ui])
            unstable = np.array([up["unstable"][i] for i in ui]) > 0.5
            ax.plot(x, np.where(unstable, np.nan, 0.0), color="k", lw=3.0, solid_capstyle="butt",
                    label="upright, stable (Floquet)")
            ax.plot(x, np.where(unstable, 0.0, np.nan), color="tab:red", lw=3.0,
                    solid_capstyle="butt", label="upright, unstable (Floquet)")
            if unstable.any():
                ax.axvspan(x[unstable].min(), x[unstable].max(), color="tab:red", alpha=0.06, lw=0)
        keys = sorted({(data["method"][i], int(data["curve"][i])) for i in rows
                       if data["kind"][i] == "resonance"})
        seen = set()
        for method, curve in keys:
            idx = [i for i in rows if data["method"][i] == method and int(data["curve"][i]) == curve
                   and data["kind"][i] == "resonance"]
            x = np.array([data["parameter"][i] for i in idx])
            y = np.array([data["amplitude_deg"][i] for i in idx])
            stable = np.array([data["stable"][i] for i in idx]) > 0.5
            # Solid where stable, dashed where unstable; segments join at the changes.
            for want, ls in ((True, "-"), (False, "--")):
                ys = np.where(stable == want, y, np.nan)
                for j in range(1, len(y)):
                    if stable[j] != stable[j - 1]:
                        ys[j if want else j - 1] = y[j if want else j - 1]
                lab = None
                key = (method, want)
                if key not in seen:
                    seen.add(key)
                    name = "averaging (4.3)-(4.4)" if method == "averaging" else \
                        "exact periodic orbit (collocation, period 2$T_e$)"
                    lab = f"{name}, {'stable' if want else 'unstable'}"
                ax.plot(x, ys, ls=ls, label=lab, **styles[method])
            folds = [i for i in idx if data["label"][i] == "LP"]
            ax.plot([data["parameter"][i] for i in folds], [data["amplitude_deg"][i] for i in folds],
                    "s", ms=4.5, mfc="white", mec=styles[method]["color"], zorder=5)
            births = [i for i in idx if data["label"][i] == "BP"]
            ax.plot([data["parameter"][i] for i in births], [0.0 for i in births], "o", ms=4.5,
                    mfc=styles[method]["color"], mec="k", mew=0.5, zorder=6)
        if panel == "tuning":
            ax.set_xlabel(r"tuning  $\omega_e / (2\omega_\phi)$  [-]   (1: $T_e = T_\phi/2$)")
            ax.set_title(f"against tuning at M = {M:.3g}", fontsize=9)
        else:
            ax.set_xlabel(r"GM variation amplitude  $M$  [-]")
            ax.set_title(r"against M at exact tuning $\omega_e = 2\omega_\phi$", fontsize=9)
        ax.set_ylabel(r"roll amplitude  [deg]")
        ax.grid(True, alpha=0.3)
        ax.set_ylim(bottom=-1.0)
    from matplotlib.lines import Line2D
    extra = [Line2D([], [], marker="s", ls="none", mfc="white", mec="0.3", ms=4.5,
                    label="fold of the steady roll"),
             Line2D([], [], marker="o", ls="none", mfc="0.6", mec="k", mew=0.5, ms=4.5,
                    label="born at the tongue boundary (pitchfork)")]
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles + extra, labels + [h.get_label() for h in extra], loc="lower center",
               ncol=4, fontsize=7, framealpha=0.9, bbox_to_anchor=(0.5, 0.03))
    fig.suptitle(f"Steady low cycle resonance (principal parametric roll) — {ship}, "
                 f"$T_\\phi$ = {T:.3g} s, $\\alpha$ = {alpha:.4f} 1/s, $c_2$ = {c2:.3g}, "
                 f"$\\beta$ = {beta:.3g}", fontsize=10)
    note = ("following/head sea (no direct roll excitation); solid = stable, dashed = unstable; "
            "shaded: upright state unstable (exact Floquet). " + provenance_note(meta))
    fig.text(0.01, 0.005, note, fontsize=6.5, color="0.3", va="bottom")
    fig.tight_layout(rect=(0, 0.14, 1, 0.95))
    fig.savefig(png)


def roll_amplitude_map(plt, np, directory, meta, png):
    data = plot_common.read_csv(os.path.join(directory, "roll_amplitude_map.csv"))
    fn = np.array(data["froude_number"])
    chi = np.array(data["heading_deg"])
    fs, cs = np.unique(fn), np.unique(chi)

    def field(name):
        g = np.full((len(cs), len(fs)), np.nan)
        g[np.searchsorted(cs, chi), np.searchsorted(fs, fn)] = np.array(data[name])
        return g

    amp = field("amplitude_deg")
    regime = field("regime")
    exact = field("upright_unstable_exact")
    tuning = field("tuning")
    ship, T, w, alpha = header(meta)
    inputs = meta.get("inputs", {})
    lam = inputs.get("lambda_over_l", float("nan"))
    M = coefficient(meta, "roll.gm_variation")

    fig, ax = plt.subplots(figsize=(8.6, 5.8), dpi=150)
    ax.set_facecolor("#f4f4f4")
    shown = np.ma.masked_where(~(amp > 0), amp)
    vmax = float(np.nanmax(amp)) if np.any(amp > 0) else 1.0
    mesh = ax.pcolormesh(fs, cs, shown, cmap="viridis", shading="auto", vmin=0, vmax=vmax)
    bar = fig.colorbar(mesh, ax=ax, pad=0.02)
    bar.set_label("steady parametric roll amplitude  [deg]")
    from matplotlib.patches import Patch
    from matplotlib.lines import Line2D
    handles = []
    if np.any(regime == 3):
        ax.contourf(fs, cs, (regime == 3).astype(float), levels=[0.5, 1.5], colors=["tab:red"],
                    alpha=0.75)
        handles.append(Patch(color="tab:red", alpha=0.75,
                             label="upright unstable, no bounded steady roll (capsize)"))
    if np.any(regime == 2):
        ax.contourf(fs, cs, (regime == 2).astype(float), levels=[0.5, 1.5], colors="none",
                    hatches=["////"])
        handles.append(Patch(facecolor="none", hatch="////", edgecolor="k",
                             label="steady roll coexists with a stable upright state"))
    if np.nanmax(exact) > 0.5 and np.nanmin(exact) < 0.5:
        ax.contour(fs, cs, exact, levels=[0.5], colors="k", linewidths=1.0, linestyles="--")
        handles.append(Line2D([], [], color="k", ls="--", lw=1.0,
                              label="upright stability boundary (exact Floquet)"))
    for level, text in ((1.0, r"$T_e = T_\phi/2$"), (0.5, r"$T_e = T_\phi$")):
        if np.nanmin(tuning) < level < np.nanmax(tuning):
            cs_line = ax.contour(fs, cs, tuning, levels=[level], colors="0.45", linewidths=0.7,
                                 linestyles=":")
            ax.clabel(cs_line, fmt={level: text}, fontsize=7, inline=True)
    handles.append(Line2D([], [], color="0.45", ls=":", lw=0.7,
                          label=r"encounter period $T_e = T_\phi/2$, $T_\phi$"))
    ax.set_xlabel(r"nominal Froude number  $Fn$  [-]")
    ax.set_ylabel(r"heading from the wave direction  $\chi$  [deg]  (0 following, 180 head)")
    ax.set_yticks(np.arange(0, 181, 30))
    if handles:
        ax.legend(handles=handles, loc="lower right", fontsize=7, framealpha=0.9)
    if not np.any(amp[cs < 90] > 0):
        ax.text(0.5 * (fs.min() + fs.max()), 18, "no low cycle resonance in following and "
                "quartering seas\nat this wavelength (encounter period too long)", ha="center",
                va="center", fontsize=8, color="0.35")
    ax.set_title(f"Parametric roll amplitude — {ship}, λ/L = {lam:g}, M = {M:.3g} at χ = 0, "
                 f"$T_\\phi$ = {T:.3g} s", fontsize=10, pad=8)
    note = ("averaged equations (4.3)-(4.4), largest stable steady state; M(χ) ∝ Grim effective "
            "wave; U = Fn√(gL), ω_e = ω − kU cos χ\n" + provenance_note(meta))
    fig.text(0.01, 0.005, note, fontsize=6.3, color="0.3", va="bottom")
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    fig.savefig(png)


def main():
    parser = argparse.ArgumentParser()
    kinds = {"stability_chart": stability_chart, "steady_amplitude": steady_amplitude,
             "roll_amplitude_map": roll_amplitude_map}
    parser.add_argument("--kind", required=True, choices=list(kinds) + ["all"])
    parser.add_argument("--dir", required=True)
    parser.add_argument("--png")
    args = parser.parse_args()
    if args.kind != "all" and not args.png:
        parser.error("--png is required unless --kind all")
    plt = plot_common.import_pyplot()
    import numpy as np

    meta = plot_common.read_json(os.path.join(args.dir, "metadata.json"))
    for kind, draw in kinds.items():
        if args.kind in (kind, "all"):
            png = args.png if args.kind == kind else os.path.join(args.dir, kind + ".png")
            draw(plt, np, args.dir, meta, png)
            plt.close("all")
    return 0


if __name__ == "__main__":
    sys.exit(main())
