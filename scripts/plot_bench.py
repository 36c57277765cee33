#!/usr/bin/python3
"""Charts for `facet bench` (Debian's python3-matplotlib): reads the CSV files in DIR and writes
PNGs beside them.

  sweep_<scene>.png      frame time (x) against error (y): RMSE in linear radiance (clamped to
                         [0, 1]; the CSV also has it at 16, raw and relative) and shadow-mask
                         mismatch, Pareto front as a line, the default settings as a star
  front_all_scenes.png   the same over the scene set: geometric means of frame time and error
                         relative to each scene's default (front_all_scenes.csv)
  scaling_*.png          frame time against resolution, shadow-casting lights, triangles
  stability_bias.png     acne and contact-edge leak against light elevation, per bias setting
  stability_resolution.png  shadow-mask mismatch against shadow-map resolution
  graph_memory.png       transient memory with and without aliasing

usage: plot_bench.py DIR
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FILTER_MARKERS = {"hard": "s", "pcf3": "o", "pcf5": "D", "poisson16": "^"}
MSAA_COLOURS = {"1": "tab:red", "2": "tab:orange", "4": "tab:blue"}


def read(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def encoding_legend(ax, pts):
    """Legend entries for the markers (filter) and colours (MSAA; hollow where the driver gave
    more samples than asked, so the row is the same frame as another)."""
    for f, m in FILTER_MARKERS.items():
        ax.scatter([], [], marker=m, color="grey", label=f)
    twins = {r["msaa"]: r["msaa_actual"] for r in pts if r.get("msaa_actual", r["msaa"]) != r["msaa"]}
    for k, c in MSAA_COLOURS.items():
        if k in twins:
            ax.scatter([], [], marker="o", facecolors="none", edgecolors=c,
                       label=f"MSAA {k}x (driver gives {twins[k]}: same frame)")
        else:
            ax.scatter([], [], marker="o", color=c, label=f"MSAA {k}x")
    ax.legend(fontsize=8, loc="upper right")


def sweep_charts(d):
    rows = []
    for f in sorted(os.listdir(d)):
        if f.startswith("sweep_") and f.endswith(".csv") and not f.startswith("sweep_passes_"):
            rows += read(os.path.join(d, f))
    scenes = sorted({r["scene"] for r in rows}, key=lambda s: (s != "builtin", s))
    for scene in scenes:
        pts = [r for r in rows if r["scene"] == scene]
        fig, axes = plt.subplots(1, 2, figsize=(13, 5.2))
        for ax, key, front_key, label in (
            (axes[0], "rmse", "pareto_rmse", "RMSE vs reference (linear radiance clamped to [0, 1])"),
            (axes[1], "mismatch_pct", "pareto_mismatch", "shadow-mask mismatch (% of pixels)"),
        ):
            for r in pts:
                # A row whose driver gave more samples than asked (llvmpipe: 2x -> 4) is hollow: it
                # is the same frame as the row it became.
                twin = r.get("msaa_actual", r["msaa"]) != r["msaa"]
                colour = MSAA_COLOURS.get(r["msaa"], "grey")
                ax.scatter(float(r["frame_ms"]), float(r[key]), marker=FILTER_MARKERS.get(r["filter"], "o"),
                           s=16 + int(r["shadow_res"]) / 90, alpha=0.75,
                           **({"facecolors": "none", "edgecolors": colour} if twin else
                              {"color": colour, "edgecolors": "none"}))
            front = sorted((float(r["frame_ms"]), float(r[key])) for r in pts if r[front_key] == "1")
            if front:
                ax.plot([p[0] for p in front], [p[1] for p in front], "k-", lw=1.2, label="Pareto front", zorder=3)
            for r in pts:
                if r["is_default"] == "1":
                    ax.scatter(float(r["frame_ms"]), float(r[key]), marker="*", s=320, facecolors="none",
                               edgecolors="black", linewidths=1.5, zorder=4,
                               label=f"default ({r['shadow_res']}, {r['filter']}, {r['msaa']}x MSAA)")
            ax.set_xlabel("median frame time (ms)")
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
        encoding_legend(axes[0], pts)
        fig.suptitle(f"{scene}: speed against accuracy (marker size = shadow resolution 512..4096)")
        fig.tight_layout()
        fig.savefig(os.path.join(d, f"sweep_{scene}.png"), dpi=110)
        plt.close(fig)


def all_scenes_chart(d):
    pts = read(os.path.join(d, "front_all_scenes.csv"))
    if not pts:
        return
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.2))
    for ax, key, front_key, label in (
        (axes[0], "rel_rmse", "pareto_rmse", "RMSE [0, 1] relative to the default (geometric mean)"),
        (axes[1], "rel_mismatch", "pareto_mismatch", "shadow mismatch relative to the default (geometric mean)"),
    ):
        for r in pts:
            twin = r["msaa_actual"] != r["msaa"]
            colour = MSAA_COLOURS.get(r["msaa"], "grey")
            ax.scatter(float(r["rel_frame_ms"]), float(r[key]), marker=FILTER_MARKERS.get(r["filter"], "o"),
                       s=16 + int(r["shadow_res"]) / 90, alpha=0.75,
                       **({"facecolors": "none", "edgecolors": colour} if twin else
                          {"color": colour, "edgecolors": "none"}))
        front = sorted((float(r["rel_frame_ms"]), float(r[key])) for r in pts if r[front_key] == "1")
        ax.plot([p[0] for p in front], [p[1] for p in front], "k-", lw=1.2, label="Pareto front", zorder=3)
        for r in pts:
            if r["is_default"] == "1":
                ax.scatter(1.0, 1.0, marker="*", s=320, facecolors="none", edgecolors="black", linewidths=1.5,
                           zorder=4, label=f"default ({r['shadow_res']}, {r['filter']}, {r['msaa']}x MSAA)")
        ax.set_xlabel("frame time relative to the default (geometric mean over the scenes)")
        ax.set_ylabel(label)
        ax.set_yscale("log")
        ax.grid(alpha=0.3, which="both")
    encoding_legend(axes[0], pts)
    fig.suptitle(f"all {pts[0]['scenes']} scenes: speed against accuracy relative to the default "
                 "(marker size = shadow resolution)")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "front_all_scenes.png"), dpi=110)
    plt.close(fig)


def line_chart(d, name, x, ys, xlabel, title, logx=False, logy=False, xscale_base=10):
    rows = read(os.path.join(d, name + ".csv"))
    if not rows:
        return
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for y, label in ys:
        ax.plot([float(r[x]) for r in rows], [float(r[y]) for r in rows], "o-", label=label)
    if logx:
        ax.set_xscale("log", base=xscale_base)
    if logy:
        ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("ms")
    ax.set_title(title)
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(d, name + ".png"), dpi=110)
    plt.close(fig)


def stability_charts(d):
    rows = read(os.path.join(d, "stability_bias.csv"))
    if rows:
        fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
        for bias in dict.fromkeys(r["bias"] for r in rows):
            pts = [r for r in rows if r["bias"] == bias]
            e = [float(r["elevation_deg"]) for r in pts]
            axes[0].plot(e, [100 * float(r["acne_fraction"]) for r in pts], "o-", label=bias)
            axes[1].plot(e, [float(r["leak_texels"]) for r in pts], "o-", label=bias)
        axes[0].set_ylabel("self-shadowed share of a lit plane (%)")
        axes[1].set_ylabel("lit gap at the contact edge (shadow texels)")
        axes[1].axhline(2.0, color="grey", ls="--", lw=1, label="limit: 2 texels")
        axes[0].axvline(5.0, color="grey", ls=":", lw=1)
        for ax in axes:
            ax.set_xlabel("light elevation (degrees)")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
        fig.suptitle("shadow acne and peter-panning against light elevation (PCF 3x3, 1024² map)")
        fig.tight_layout()
        fig.savefig(os.path.join(d, "stability_bias.png"), dpi=110)
        plt.close(fig)
    rows = read(os.path.join(d, "stability_resolution.csv"))
    if rows:
        fig, ax = plt.subplots(figsize=(7, 4.5))
        ax.plot([int(r["shadow_res"]) for r in rows], [float(r["mismatch_pct"]) for r in rows], "o-")
        ax.set_xscale("log", base=2)
        ax.set_xlabel("shadow map resolution (texels per side)")
        ax.set_ylabel("shadow-mask mismatch (% of pixels)")
        ax.set_title("built-in scene: error against shadow resolution (PCF 3x3)")
        ax.grid(alpha=0.3, which="both")
        fig.tight_layout()
        fig.savefig(os.path.join(d, "stability_resolution.png"), dpi=110)
        plt.close(fig)


def graph_chart(d):
    rows = read(os.path.join(d, "graph_cost.csv"))
    if not rows:
        return
    fig, ax = plt.subplots(figsize=(7, 4.5))
    names = [r["pipeline"].replace(".json", "") for r in rows]
    xs = range(len(rows))
    ax.bar([x - 0.2 for x in xs], [int(r["bytes_unaliased"]) / 2**20 for r in rows], 0.4, label="without aliasing")
    ax.bar([x + 0.2 for x in xs], [int(r["bytes_aliased"]) / 2**20 for r in rows], 0.4, label="with aliasing")
    ax.set_xticks(list(xs))
    ax.set_xticklabels(names)
    ax.set_ylabel("transient memory (MiB)")
    ax.set_title("render graph: transient memory")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(d, "graph_memory.png"), dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    d = sys.argv[1]
    sweep_charts(d)
    all_scenes_chart(d)
    line_chart(d, "scaling_resolution", "megapixels", [("frame_ms", "frame"), ("gpu_ms", "GPU (passes)")],
               "megapixels", "frame time against resolution (default pipeline)", logx=True, xscale_base=2)
    line_chart(d, "scaling_lights", "lights", [("frame_ms", "frame"), ("shadow_gpu_ms", "ShadowDepth GPU timer (llvmpipe defers it into PBRForward)")],
               "shadow-casting lights", "frame time against shadow-casting lights")
    line_chart(d, "scaling_triangles", "triangles", [("frame_ms", "frame"), ("gpu_ms", "GPU (passes)")],
               "triangles (64 instanced spheres + ground)", "frame time against triangle count", logx=True,
               logy=True)
    stability_charts(d)
    graph_chart(d)
    written = sorted(f for f in os.listdir(d) if f.endswith(".png"))
    print("plot_bench: " + ", ".join(written))
    return 0


if __name__ == "__main__":
    sys.exit(main())
