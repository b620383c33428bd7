"""Plots of docs/validation.md "Modified dynamic boundaries": DBC against mDBC.

    plot_mdbc.py RUNS_DIR IMG_DIR

RUNS_DIR holds what tools/run_mdbc_validation.sh writes: still-water-{dbc,mdbc}/,
floating-box-2d-{dbc,mdbc}/, floating-box-3d-{dbc,mdbc}/ and fridsma-{dbc,mdbc}/ (froude tow).
"""
import csv
import glob
import os
import sys

import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vtp_read import read_vtp  # noqa: E402

MODELS = [("dbc", "DBC", "tab:red"), ("mdbc", "mDBC (free slip)", "tab:blue")]


def table(path):
    rows = list(csv.DictReader(open(path)))
    return {k: np.array([float(r[k]) if r[k] not in ("", "nan") else np.nan for r in rows]) for k in rows[0]
            if k not in ("status", "steady")}


def still_water(runs, img):
    """The side wall's interface pressure over depth at the last snapshot against rho0 g (H - z)."""
    fig, ax = plt.subplots(figsize=(5, 4))
    for key, label, colour in MODELS:
        snaps = sorted(glob.glob(os.path.join(runs, f"still-water-{key}", "snapshots", "particles_*.vtp")))
        if not snaps:
            continue
        s = read_vtp(snaps[-1])
        pos, p, kind = s["position"], s["pressure"], s["type"]
        wall = (kind == 1) & (np.abs(pos[:, 0] + 0.005) < 1e-4) & (pos[:, 2] > 0)
        fluid = (kind == 0) & (np.abs(pos[:, 0] - 0.005) < 1e-3)
        ax.plot(p[wall], pos[wall, 2], ".", color=colour, label=f"{label}: first wall layer")
        ax.plot(p[fluid], pos[fluid, 2], "x", color=colour, ms=3, alpha=0.5, label=f"{label}: first fluid column")
    z = np.linspace(0, 0.5, 20)
    ax.plot(1000 * 9.81 * (0.5 - z), z, "k-", lw=1, label="rho0 g (H - z)")
    ax.set_xlabel("pressure (Pa)")
    ax.set_ylabel("z (m)")
    ax.set_title("Still water, side wall at x = 0 (dp 0.01 m, t = 1.5 s)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(img, "mdbc-still-water.png"), dpi=120)


def floating_boxes(runs, img):
    """The draft from the level gauges against time, one panel per box dimension that was run."""
    dims = [d for d in ("2d", "3d") if any(os.path.exists(os.path.join(runs, f"floating-box-{d}-{k}", "bodies", "box.csv"))
                                           for k, _, _ in MODELS)]
    if not dims:
        return
    fig, axes = plt.subplots(1, len(dims), figsize=(4.5 * len(dims), 3.5), squeeze=False)
    for ax, dim in zip(axes[0], dims):
        for key, label, colour in MODELS:
            d = os.path.join(runs, f"floating-box-{dim}-{key}")
            if not os.path.exists(os.path.join(d, "bodies", "box.csv")):
                continue
            b = table(os.path.join(d, "bodies", "box.csv"))
            left, right = table(os.path.join(d, "gauges", "level_left.csv")), table(os.path.join(d, "gauges", "level_right.csv"))
            level = 0.5 * (np.interp(b["time_s"], left["time_s"], left["z_m"]) + np.interp(b["time_s"], right["time_s"], right["z_m"]))
            ax.plot(b["time_s"], level - (b["z_m"] - 0.1), color=colour, lw=0.8, label=label)  # the box is 0.2 m tall
        ax.axhline(0.1, color="k", lw=0.8, label="M / (rho A)")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("draft (m)")
        ax.set_title(f"Floating box {dim.upper()}")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(img, "mdbc-floating-box.png"), dpi=120)


def fridsma(runs, img):
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.5))
    sav = None
    for key, label, colour in MODELS:
        path = os.path.join(runs, f"fridsma-{key}", "results.csv")
        if not os.path.exists(path):
            continue
        r = table(path)
        sav = r
        for dp in sorted(set(r["dp_m"])):
            m = r["dp_m"] == dp
            style = dict(color=colour, marker="o" if dp == max(r["dp_m"]) else "s", label=f"{label}, dp {dp:g} m")
            axes[0].plot(r["speed_mps"][m], r["resistance_N"][m], **style)
            axes[1].plot(r["speed_mps"][m], r["trim_deg"][m], **style)
            axes[2].plot(r["speed_mps"][m], 1000 * r["heave_m"][m], **style)
    if sav is not None:
        axes[0].plot(sav["speed_mps"], sav["savitsky_resistance_N"], "k--", label="Savitsky")
        axes[1].plot(sav["speed_mps"], sav["savitsky_trim_deg"], "k--", label="Savitsky")
    for ax, name in zip(axes, ("resistance (N)", "running trim (deg)", "heave (mm)")):
        ax.set_xlabel("V (m/s)")
        ax.set_ylabel(name)
        ax.legend(fontsize=7)
    fig.suptitle("Fridsma L/b 5 hull, 7 kg: DBC against mDBC")
    fig.tight_layout()
    fig.savefig(os.path.join(img, "mdbc-fridsma.png"), dpi=120)


def main():
    runs, img = sys.argv[1], sys.argv[2]
    os.makedirs(img, exist_ok=True)
    still_water(runs, img)
    floating_boxes(runs, img)
    fridsma(runs, img)


if __name__ == "__main__":
    main()
