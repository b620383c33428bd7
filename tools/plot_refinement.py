#!/usr/bin/env python3
"""Refinement levels against uniform runs (docs/validation.md "Refinement levels").

  tools/plot_refinement.py RUNS_DIR OUT_DIR    (RUNS_DIR from tools/run_refinement_validation.sh)

Writes OUT_DIR/refinement.png: the 2-D dam break's surge front and the channel's levels and speeds
in and behind the refined box, for the refined run and the uniform runs at both dp; and the falling
wedge's vertical velocity on the fine level of a box round it (whole and half tank, and a smaller
box following it) against the uniform runs.
"""
import csv
import os
import sys

import matplotlib.pyplot as plt


def series(path):
    with open(path) as f:
        rows = list(csv.reader(f))[1:]
    return [float(r[0]) for r in rows], [float(r[1]) for r in rows]


def main(runs, out):
    fig, ax = plt.subplots(1, 4, figsize=(20, 4.2))
    styles = {"refined": ("C3", "-", "refined (0.02 / 0.01 m; 0.04 / 0.02 m)"),
              "fine": ("k", "--", "uniform fine"), "coarse": ("C0", ":", "uniform coarse")}
    for run, (colour, line, label) in styles.items():
        t, x = series(os.path.join(runs, f"dambreak-{run}", "gauges", "front.csv"))
        ax[0].plot(t, x, color=colour, ls=line, label=label)
        for gauge, a in (("h_x14", 1), ("h_x22", 1), ("u_x14_z02", 2), ("u_x22_z02", 2)):
            t, v = series(os.path.join(runs, f"channel-{run}", "gauges", gauge + ".csv"))
            behind = "x22" in gauge  # behind the box: lighter
            ax[a].plot(t, v, color=colour, ls=line, lw=1, alpha=0.45 if behind else 1.0,
                       label=f"{label.split(' (')[0]}, x = {'2.2' if behind else '1.4'} m")
    ax[0].axhline(1.0, color="grey", lw=0.8)
    ax[0].text(0.01, 1.01, "box's downstream face", color="grey", fontsize=8)
    ax[0].set(xlabel="t (s)", ylabel="surge front x (m)", title="2-D dam break: column and surge in the box")
    ax[1].set(xlabel="t (s)", ylabel="water level (m)", title="channel 3 m/s: level in (1.4) and behind (2.2) the box")
    ax[2].set(xlabel="t (s)", ylabel="u at z = 0.2 m (m/s)", title="channel: speed in and behind the box")
    wedge = dict(styles)
    wedge["half"] = ("C2", "-.", "refined, half tank (symmetry plane)")
    wedge["following"] = ("C4", ":", "refined, a smaller box following the wedge")
    for run, (colour, line, label) in wedge.items():
        with open(os.path.join(runs, f"wedge-{run}", "bodies", "wedge.csv")) as f:
            rows = list(csv.DictReader(f))
        ax[3].plot([float(r["time_s"]) for r in rows], [-float(r["vz_mps"]) for r in rows], color=colour, ls=line,
                   label=label.replace("0.02 / 0.01 m; 0.04 / 0.02 m", "0.02 / 0.01 m"))
    ax[3].set(xlabel="t (s)", ylabel="downward velocity (m/s)", title="wedge drop: the wedge on the fine level")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    fig.tight_layout()
    os.makedirs(out, exist_ok=True)
    fig.savefig(os.path.join(out, "refinement.png"), dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
