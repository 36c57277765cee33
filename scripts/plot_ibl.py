#!/usr/bin/python3
"""The IBL chart for `facet bench` (Debian's python3-matplotlib): reads DIR/ibl_prefilter.csv
(SpecularPrefilter with N importance samples against a 4096-sample reference) and writes
DIR/ibl_prefilter.png: error (RMS relative, and the worst roughness level) and bake time against
N, log-log, with the default N marked.

usage: plot_ibl.py DIR [DEFAULT_N]
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    d = sys.argv[1] if len(sys.argv) > 1 else "docs/bench"
    default_n = int(sys.argv[2]) if len(sys.argv) > 2 else 512
    path = os.path.join(d, "ibl_prefilter.csv")
    if not os.path.exists(path):
        print(f"plot_ibl.py: no {path}", file=sys.stderr)
        return 1
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    envs = []
    for r in rows:
        if r["environment"] not in envs:
            envs.append(r["environment"])
    colours = ["tab:blue", "tab:purple", "tab:green", "tab:brown"]
    fig, ax = plt.subplots(figsize=(7.5, 4.5), dpi=100)
    ax2 = ax.twinx()
    for k, env in enumerate(envs):
        sel = [r for r in rows if r["environment"] == env]
        n = [int(r["samples"]) for r in sel]
        rms = [100.0 * float(r["rms_relative"]) for r in sel]
        worst = [100.0 * float(r["max_level_error"]) for r in sel]
        c = colours[k % len(colours)]
        ax.loglog(n, rms, "o-", color=c, label=f"{env}: RMS relative error")
        ax.loglog(n, worst, "s--", color=c, alpha=0.6, label=f"{env}: worst roughness level")
        if default_n in n:
            i = n.index(default_n)
            ax.plot([default_n], [worst[i]], "*", ms=15, color="tab:red",
                    label=f"default N = {default_n}" if k == 0 else None)
        if k == 0:
            ms = [float(r["bake_ms"]) for r in sel]
            ax2.loglog(n, ms, "^-", color="tab:orange", label="bake time (ms)")
            ref = [rms[0] * (n[0] / x) ** 0.5 for x in n]
            ax.loglog(n, ref, ":", color="grey", label="1/sqrt(N)")
            ticks = n
    ax.set_xticks(ticks)
    ax.set_xticklabels([str(x) for x in ticks])
    ax.minorticks_off()
    ax.axhline(1.0, color="tab:green", lw=0.8)
    ax.set_xlabel("importance samples per texel (N)")
    ax.set_ylabel("error against 4096 samples (%)")
    ax2.set_ylabel("prefilter bake time (ms, llvmpipe, 2 cores)", color="tab:orange")
    size = rows[0].get("size", "")
    levels = rows[0].get("levels", "")
    ax.set_title(f"SpecularPrefilter convergence ({size}² × 6 faces × {levels} roughness levels)",
                 fontsize=10)
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, fontsize=7, loc="lower left")
    ax.grid(True, which="both", alpha=0.25)
    fig.tight_layout()
    out = os.path.join(d, "ibl_prefilter.png")
    fig.savefig(out)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
