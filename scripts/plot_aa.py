#!/usr/bin/env python3
"""Chart of an anti-aliasing bench CSV (scripts/bench-taa.sh, scripts/bench-viewer-aa.sh):
RMSE against the 16x supersampled image over the time to reach the point (TAA: N frames x the
frame time, a curve labelled by N; the spatial methods: one frame, a point each).
Usage: plot_aa.py CSV PNG TITLE   (needs matplotlib: Debian's python3-matplotlib)"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

NAMES = {"msaa1": "no AA", "noaa": "no AA", "msaa4": "MSAA 4x", "fxaa": "FXAA 12"}


def main():
    src, png, title = sys.argv[1], sys.argv[2], sys.argv[3]
    rows = list(csv.DictReader(open(src)))
    taa = [r for r in rows if r["method"] == "taa"]
    fig, ax = plt.subplots(figsize=(6.4, 4))
    ax.plot([float(r["time_to_point_ms"]) for r in taa], [float(r["rmse"]) for r in taa], "o-",
            label="TAA after N still frames")
    for r in taa:
        ax.annotate(r["frames"], (float(r["time_to_point_ms"]), float(r["rmse"])),
                    textcoords="offset points", xytext=(4, 4), fontsize=8)
    for r in rows:
        if r["method"] != "taa":
            ax.plot(float(r["time_to_point_ms"]), float(r["rmse"]), "s",
                    label=NAMES.get(r["method"], r["method"]) + " (one frame)")
    ax.set_xscale("log")
    ax.set_xlabel("time to reach the point, ms of llvmpipe GPU time (log)")
    ax.set_ylabel("RMSE vs 16x supersampled (8-bit units)")
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=100)


if __name__ == "__main__":
    main()
