#!/usr/bin/python3
"""Half tank against whole tank: the rig's drag, the hull's pitch and heave over time
for a tow run built as its half (tank.symmetry: true) and as the whole tank.

Usage: MPLBACKEND=Agg /usr/bin/python3 tools/plot_symmetry.py HALF_RUN_DIR WHOLE_RUN_DIR OUT.png
(run folders: DIR/runs/<id> of two `froude tow` sweeps, tools/run_symmetry_validation.sh)."""
import csv
import sys

import matplotlib.pyplot as plt


def columns(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def main(half, whole, out):
    fig, ax = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for run, style, label in ((whole, "-", "whole tank (periodic side walls)"), (half, "--", "half tank (mirror planes)")):
        j = columns(f"{run}/joints/rig.csv")
        b = columns(f"{run}/bodies/hull.csv")
        ax[0].plot(j["time_s"], [-f for f in j["fx_N"]], style, label=label)
        ax[1].plot(b["time_s"], b["pitch_deg"], style, label=label)
        ax[2].plot(b["time_s"], [z - b["z_m"][0] for z in b["z_m"]], style, label=label)
    ax[0].set_ylabel("drag -fx (N)")
    ax[1].set_ylabel("pitch about y (deg)")
    ax[2].set_ylabel("CoG rise (m)")
    ax[2].set_xlabel("time (s)")
    ax[0].legend()
    for a in ax:
        a.grid(alpha=0.3)
    fig.suptitle("Demo hull at Fr 1, dp = 0.03 m: half against whole tank")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main(*sys.argv[1:4])
