#!/usr/bin/python3
"""Validation plots for docs/validation.md from the runs made by tools/run_validation.sh.

Usage: MPLBACKEND=Agg /usr/bin/python3 tools/plot_validation.py RUNS_DIR docs/img
Writes still-water-pressure.png and dambreak-front.png and prints the numbers quoted in the docs.
"""
import csv
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "tests", "data", "dambreak-front")


def gauge(path):
    with open(path) as f:
        rows = list(csv.reader(f))[1:]
    return [float(r[0]) for r in rows], [float(r[1]) for r in rows]


def table(name):
    xs, ys = [], []
    for line in open(os.path.join(DATA, name)):
        if line.startswith("#"):
            continue
        a, b = line.split()[:2]
        if a != "NaN" and b != "NaN":
            xs.append(float(a))
            ys.append(float(b))
    return xs, ys


def interp(xs, ys, x):
    for i in range(1, len(xs)):
        if x <= xs[i]:
            w = (x - xs[i - 1]) / (xs[i] - xs[i - 1])
            return ys[i - 1] + w * (ys[i] - ys[i - 1])
    return ys[-1]


def still_water(runs, out):
    t, p = gauge(os.path.join(runs, "still-water-2d", "gauges", "p_bottom.csv"))
    tl, lv = gauge(os.path.join(runs, "still-water-2d", "gauges", "level.csv"))
    sel = [i for i, x in enumerate(tl) if 1.2 <= x <= 1.5]
    level = sum(lv[i] for i in sel) / len(sel)
    ref = 1000 * 9.81 * (level - 0.05)
    selp = [i for i, x in enumerate(t) if 1.2 <= x <= 1.5]
    mean = sum(p[i] for i in selp) / len(selp)
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(t, p, lw=0.8, label="SPH, gauge p_bottom (x = 0.5 m, z = 0.05 m)")
    ax.axhline(ref, color="k", ls="--", label="hydrostatic rho0 g (H_s - z)")
    ax.axvspan(1.2, 1.5, color="0.9", label="averaging window")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("gauge pressure (Pa)")
    ax.set_ylim(0.8 * ref, 1.2 * ref)
    ax.legend(fontsize=8)
    ax.set_title("Still water, dp = H/50: mean %.1f Pa vs %.1f Pa (%+.2f %%)" % (mean, ref, 100 * (mean - ref) / ref),
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "still-water-pressure.png"), dpi=120)
    print("still water: level %.4f m, p_bottom %.1f Pa, hydrostatic %.1f Pa, error %+.2f %%"
          % (level, mean, ref, 100 * (mean - ref) / ref))


def dambreak(runs, out):
    H, L0, g = 0.3, 0.6, 9.81
    ts = math.sqrt(H / g)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    et, ex = table("lobovsky-2014-etsin-H03.dat")
    ax.plot(et, ex, "k-", lw=2, label="Lobovsky et al. 2014, ETSIN H = 0.3 m")
    for name, mk in (("martin-moyce-1952-H0057.dat", "s"), ("martin-moyce-1952-H0114.dat", "^")):
        mx, my = table(name)
        ax.plot(mx, my, mk, mfc="none", color="0.4", label="Martin & Moyce 1952 (%s)" % name.split("-")[-1][:-4])
    for run, label in (("lobovsky-h30", "SPH dp = H/30"), ("lobovsky-h60", "SPH dp = H/60")):
        path = os.path.join(runs, run, "gauges", "front.csv")
        if not os.path.exists(path):
            continue
        t, x = gauge(path)
        T = [v / ts for v in t]
        X = [(v - L0) / H for v in x]
        ax.plot(T, X, lw=1.2, label=label)
        errs = [abs(X[i] - interp(et, ex, T[i])) / interp(et, ex, T[i]) for i in range(len(T)) if 1 <= T[i] <= 2.5]
        print("dam break %s: mean |X - X_ETSIN| / X_ETSIN over 1 <= T <= 2.5 = %.2f %%" % (label, 100 * sum(errs) / len(errs)))
    ax.set_xlim(0, 3.5)
    ax.set_ylim(0, 3.5)
    ax.set_xlabel("T = t sqrt(g/H)")
    ax.set_ylabel("X = (x_front - L0) / H")
    ax.legend(fontsize=8)
    ax.set_title("2-D dam break surge front (Lobovsky geometry)", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "dambreak-front.png"), dpi=120)


def main():
    runs, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    still_water(runs, out)
    dambreak(runs, out)


if __name__ == "__main__":
    main()
