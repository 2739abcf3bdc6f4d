#!/usr/bin/env python3
"""GZ curves of `capsize ship hydrostatics`: calm water, crest and trough amidships, with GM.

Usage: plot_hydrostatics.py --gz gz.csv --meta metadata.json --png gz.png [--gm-wave gm_wave.csv]

Left panel: righting lever GZ against heel (free sinkage and trim), with the initial slope GM
drawn as the usual line from the origin to GM at one radian (57.3 deg) and the angle of
vanishing stability marked. Right panel (with a wave): GM against the position of G on the wave.
"""
import argparse
import math

import plot_common

STYLE = {
    "calm": dict(color="black", lw=1.8, ls="-", label="calm water"),
    "crest": dict(color="tab:red", lw=1.6, ls="--", label="wave crest amidships"),
    "trough": dict(color="tab:blue", lw=1.6, ls="-.", label="wave trough amidships"),
}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--gz", required=True)
    parser.add_argument("--meta", required=True)
    parser.add_argument("--png", required=True)
    parser.add_argument("--gm-wave")
    args = parser.parse_args()
    plt = plot_common.import_pyplot()

    gz = plot_common.read_csv(args.gz)
    meta = plot_common.read_json(args.meta)
    res = meta.get("results", {})
    ship = res.get("ship", "ship")
    wave = res.get("wave")
    heel = gz["heel_deg"]
    panels = 2 if args.gm_wave else 1
    fig, axes = plt.subplots(1, panels, figsize=(12.5 if panels == 2 else 8.0, 5.4), dpi=150,
                             gridspec_kw={"width_ratios": [1.7, 1.0]} if panels == 2 else None)
    ax = axes[0] if panels == 2 else axes
    ymax, ymin = 0.0, 0.0
    for name in ("calm", "crest", "trough"):
        key = "gz_" + name
        if key not in gz:
            continue
        info = res.get("gz", {}).get(name, {})
        gm = info.get("gm")
        style = dict(STYLE[name])
        if gm is not None:
            style["label"] += f"  (GM = {gm:.3f} m)"
        ax.plot(heel, gz[key], **style)
        ymax = max(ymax, max(gz[key]))
        ymin = min(ymin, min(gz[key]))
        if gm is not None and gm > 0:
            # The GM construction: the tangent of GZ at the origin, which reaches GM at 1 rad.
            one_rad = math.degrees(1.0)
            ax.plot([0.0, one_rad], [0.0, gm], color=style["color"], lw=0.8, ls=":")
            ax.plot([one_rad, one_rad], [0.0, gm], color=style["color"], lw=0.8, ls=":")
        vanish = info.get("vanishing_angle_deg")
        if vanish is not None:
            ax.plot([vanish], [0.0], marker="o", ms=4, color=style["color"])
    # Frame the curves (the GM tangents are clipped); say where the calm-water tangent reaches GM.
    span = max(ymax - ymin, 1e-6)
    top = ymax + 0.45 * span
    ax.set_ylim(ymin - 0.08 * span, top)
    calm_gm = res.get("gz", {}).get("calm", {}).get("gm")
    if calm_gm:
        reach = min(math.degrees(top / calm_gm), math.degrees(1.0)) if calm_gm > 0 else 0
        ax.annotate(f"tangent at 0 deg: GM = {calm_gm:.3f} m at 57.3 deg (1 rad)",
                    xy=(0.6 * reach, 0.6 * reach * math.radians(1) * calm_gm),
                    xytext=(0.6 * reach + 6, 0.6 * reach * math.radians(1) * calm_gm), fontsize=7,
                    va="center", color="black")
    ax.axhline(0.0, color="grey", lw=0.7)
    ax.set_xlim(0.0, max(heel))
    ax.set_xticks(range(0, int(max(heel)) + 1, 10 if max(heel) <= 90 else 20))
    ax.set_xlabel(r"heel angle $\varphi$  [deg]")
    ax.set_ylabel("righting lever GZ  [m]")
    ax.grid(True, lw=0.4, alpha=0.6)
    ax.legend(loc="upper right", fontsize=8, framealpha=0.9)
    title = f"Righting levers of {ship}, free sinkage and trim"
    eq = res.get("equilibrium", {})
    kg_label = "KG (fluid, from the given GM)" if res.get("kg_from_gm") else "KG"
    sub = (f"displacement {res.get('mass', 0) / 1000:.1f} t, {kg_label} {res.get('kg', 0):.3f} m, "
           f"draughts aft/fore {eq.get('draught_aft', 0):.3f}/{eq.get('draught_fore', 0):.3f} m")
    if wave:
        sub += (f"\nwave $\\lambda/L$ = {wave['lambda_over_l']:g}, $H/\\lambda$ = "
                f"{wave['steepness']:g} (H = {wave['height']:.2f} m), heading "
                f"{wave['heading_deg']:g} deg; {wave['pressure']}")
    ax.set_title(title + "\n" + sub, fontsize=9)

    if panels == 2:
        gmw = plot_common.read_csv(args.gm_wave)
        ax2 = axes[1]
        x = list(gmw["xi_over_lambda"]) + [1.0]
        y = list(gmw["gm"]) + [gmw["gm"][0]]
        ax2.plot(x, y, color="tab:purple", lw=1.6, marker="o", ms=3)
        calm = res.get("gz", {}).get("calm", {}).get("gm")
        if calm is not None:
            ax2.axhline(calm, color="black", lw=0.9, ls="-", label=f"calm water {calm:.3f} m")
        lcg = res.get("lcg", 0.0)
        if wave:
            for frac, lab in ((0.5, "crest"), (0.0, "trough")):
                xg = (frac + lcg / wave["length"]) % 1.0
                ax2.axvline(xg, color=STYLE[lab]["color"], lw=0.8, ls=":")
                ax2.text(xg, ax2.get_ylim()[1], f" {lab}\n amidships", fontsize=7, va="top",
                         color=STYLE[lab]["color"])
        ax2.set_xlim(0.0, 1.0)
        ax2.set_xlabel(r"position of G on the wave $\xi_G/\lambda$  (0: trough at G)")
        ax2.set_ylabel("metacentric height GM  [m]")
        ax2.set_title("GM along the wave (upright, free sinkage and trim)", fontsize=9)
        ax2.grid(True, lw=0.4, alpha=0.6)
        ax2.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(args.png)


if __name__ == "__main__":
    main()
