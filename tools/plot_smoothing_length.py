#!/usr/bin/env python3
"""The smoothing length h/dp = 1.5 against 2 (docs/validation.md, "The smoothing length").

Reads the run folders tools/run_smoothing_length.sh writes (RUNS/lob30-R, lob60-R, db3-R for R in
1.5 and 2.0) and prints, per run: the 2-D dam break's mean |X - X_ETSIN| / X_ETSIN over
1 <= T <= 2.5 (as docs/validation.md scores the Lobovsky front) with its sign and X at T = 2.5; the
3-D dam break's surge arrival at the level gauges and P1's rise. Writes smoothing-length.png.

Usage: MPLBACKEND=Agg /usr/bin/python3 tools/plot_smoothing_length.py RUNS OUT_DIR
"""
import math
import os
import sys

import matplotlib.pyplot as plt

HERE = os.path.dirname(os.path.abspath(__file__))
ETSIN = os.path.join(HERE, "..", "tests", "data", "dambreak-front", "lobovsky-2014-etsin-H03.dat")
H, L0, G = 0.3, 0.6, 9.81
RATIOS = ("1.5", "2.0")


def table(path):
    xs, ys = [], []
    with open(path) as f:
        for line in f:
            a = line.replace(",", " ").split()
            try:
                xs.append(float(a[0]))
                ys.append(float(a[1]))
            except (ValueError, IndexError):
                pass  # headers and comments
    return xs, ys


def interp(xs, ys, x):
    for i in range(1, len(xs)):
        if xs[i] >= x:
            t = (x - xs[i - 1]) / (xs[i] - xs[i - 1])
            return ys[i - 1] + t * (ys[i] - ys[i - 1])
    return ys[-1]


def first_above(t, v, threshold):
    return next((a for a, b in zip(t, v) if b > threshold), float("nan"))


def front(run):
    t, x = table(os.path.join(run, "gauges", "front.csv"))
    ts = math.sqrt(H / G)
    return [v / ts for v in t], [(v - L0) / H for v in x]


def score(T, X, et, ex):
    rel = [(X[i] - interp(et, ex, T[i])) / interp(et, ex, T[i]) for i in range(len(T)) if 1 <= T[i] <= 2.5]
    return 100 * sum(abs(r) for r in rel) / len(rel), 100 * sum(rel) / len(rel)


def main(runs, out):
    et, ex = table(ETSIN)
    fig, (a2, a3) = plt.subplots(1, 2, figsize=(11, 4.5))
    a2.plot(et, ex, "k-", lw=2, label="Lobovsky et al. 2014, ETSIN")
    for res, style in (("30", "--"), ("60", "-")):
        for r in RATIOS:
            run = os.path.join(runs, "lob%s-%s" % (res, r))
            if not os.path.isdir(run):
                continue
            T, X = front(run)
            mean_abs, signed = score(T, X, et, ex)
            print("2-D dam break dp = H/%s, h/dp %s: mean |X - X_ETSIN| / X_ETSIN %.2f %% (signed %+.2f %%), "
                  "X(T = 2.5) %.3f" % (res, r, mean_abs, signed, interp(T, X, 2.5)))
            a2.plot(T, X, style, lw=1.2, label="dp = H/%s, h/dp = %s" % (res, r))
    a2.set_xlim(0, 2.7)
    a2.set_ylim(0, 3.5)
    a2.set_xlabel("T = t sqrt(g/H)")
    a2.set_ylabel("X = (x_front - L0) / H")
    a2.set_title("2-D dam break front (Lobovsky geometry)", fontsize=9)
    a2.legend(fontsize=7)
    for r in RATIOS:
        run = os.path.join(runs, "db3-%s" % r)
        if not os.path.isdir(run):
            continue
        arrivals = []
        for g in ("h_x1488", "h_x0992", "h_x0496"):
            t, z = table(os.path.join(run, "gauges", g + ".csv"))
            arrivals.append("%s %.3f s" % (g, first_above(t, z, 0.02)))
            if g == "h_x0992":
                a3.plot(t, z, lw=1.2, label="level at x = 0.992 m, h/dp = %s" % r)
        t, p = table(os.path.join(run, "gauges", "P1.csv"))
        print("3-D dam break dp = 0.02 m, h/dp %s: surge (level > 0.02 m) at %s; P1 above 500 Pa at %.3f s"
              % (r, ", ".join(arrivals), first_above(t, p, 500)))
    a3.set_xlabel("t (s)")
    a3.set_ylabel("water level (m)")
    a3.set_title("SPHERIC-2 3-D dam break, dp = 0.02 m", fontsize=9)
    a3.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "smoothing-length.png"), dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
