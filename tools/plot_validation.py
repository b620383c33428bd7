#!/usr/bin/python3
"""Validation plots for docs/validation.md from the runs made by tools/run_validation.sh.

Usage: MPLBACKEND=Agg /usr/bin/python3 tools/plot_validation.py RUNS_DIR docs/img
Writes still-water-pressure.png, dambreak-front.png, poiseuille-profile.png and channel-2d.png
(and channel-3d.png when that run exists) and prints the numbers quoted in the docs.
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


def poiseuille_exact(z, t, F=2e-4, nu=1e-6, L=1e-3):
    u = F / (2 * nu) * z * (L - z)
    for n in range(200):
        m = 2 * n + 1
        u -= 4 * F * L * L / (nu * math.pi ** 3 * m ** 3) * math.sin(math.pi * z * m / L) * \
            math.exp(-m * m * math.pi ** 2 * nu * t / (L * L))
    return u


def pvd_entries(path):
    import re
    text = open(path).read()
    return [(float(t), f) for t, f in re.findall(r'timestep="([^"]+)" part="0" file="([^"]+)"', text)]


def poiseuille(runs, out):
    sys.path.insert(0, HERE)
    from vtp_read import read_vtp
    snap = os.path.join(runs, "poiseuille-2d", "snapshots")
    entries = pvd_entries(os.path.join(snap, "particles.pvd"))
    umax = 2.5e-5
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for target in (0.0225, 0.045, 0.1125, 0.225, 1.0):
        t, f = min(entries, key=lambda e: abs(e[0] - target))
        d = read_vtp(os.path.join(snap, f))
        fl = d["type"] == 0
        z, u = d["position"][fl, 2], d["velocity"][fl, 0]
        zs = [i * 1e-3 / 200 for i in range(201)]
        line, = ax.plot([poiseuille_exact(v, t) / umax for v in zs], [v * 1e3 for v in zs], "-", lw=1)
        ax.plot(u / umax, z * 1e3, ".", ms=3, color=line.get_color(), label="t = %.4f s" % t)
        err = max(abs(float(u[i]) - poiseuille_exact(float(z[i]), t)) for i in range(len(z))) / umax
        print("poiseuille t = %.4f s: max |u - u_exact| = %.2f %% of u_max" % (t, 100 * err))
    ax.set_xlabel("u / u_max (u_max = 2.5e-5 m/s)")
    ax.set_ylabel("z (mm)")
    ax.legend(fontsize=8, title="dots: SPH, lines: Morris et al. 1997 series", title_fontsize=8)
    ax.set_title("Poiseuille start-up, 40 particles across, periodic in x", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "poiseuille-profile.png"), dpi=120)


def channel(runs, out, name, dp, H=0.5, U=3.0, width=None, window=(2, 5)):
    g = os.path.join(runs, name, "gauges")
    if not os.path.exists(g):
        return
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    for k in ("h_x1", "h_x26", "h_x42"):
        t, h = gauge(os.path.join(g, k + ".csv"))
        a1.plot(t, h, lw=0.8, label=k.replace("h_x", "level at x = ").replace("26", "2.6").replace("42", "4.2")
                .replace("= 1", "= 1.0") + " m")
        w = [h[i] for i in range(len(t)) if window[0] <= t[i] <= window[1]]
        print("%s %s over %g-%g s: min %.4f max %.4f m (max error %.2f %%)" % (name, k, window[0], window[1], min(w),
              max(w), 100 * max(abs(v - H) for v in w) / H))
    a1.axhline(H, color="k", ls="--", lw=0.8)
    a1.axhspan(H * 0.98, H * 1.02, color="0.9")
    a1.set_ylabel("water level (m)")
    a1.set_ylim(H * 0.9, H * 1.1)
    a1.legend(fontsize=7)
    t, u = gauge(os.path.join(g, "u_x26.csv"))
    a2.plot(t, u, lw=0.8, label="u at x = 2.6 m, z = 0.25 m")
    w = [u[i] for i in range(len(t)) if window[0] <= t[i] <= window[1]]
    print("%s u_x26 over %g-%g s: min %.4f max %.4f m/s (max error %.2f %%)" % (name, window[0], window[1], min(w),
          max(w), 100 * max(abs(v - U) for v in w) / U))
    a2.axhline(U, color="k", ls="--", lw=0.8)
    a2.axhspan(U * 0.98, U * 1.02, color="0.9")
    a2.set_ylim(U * 0.9, U * 1.1)
    a2.set_ylabel("u (m/s)")
    a2.set_xlabel("t (s)")
    a2.legend(fontsize=7)
    import json
    sm = json.load(open(os.path.join(runs, name, "summary.json")))
    ideal = U * H / dp ** 2 * sm["sim_time_s"] if width is None else U * H * width / dp ** 3 * sm["sim_time_s"]
    extra = (", ideal %.0f" % ideal) if ideal else ""
    a1.set_title("%s, dp = %.4g m: %d particles in, %d out%s (grey: +-2 %%)" % (name, dp, sm["particles_in"],
                 sm["particles_out"], extra), fontsize=9)
    print("%s: particles in %d, out %d%s, final count %d" % (name, sm["particles_in"], sm["particles_out"], extra,
                                                               sm["particles"]))
    fig.tight_layout()
    fig.savefig(os.path.join(out, name + ".png"), dpi=120)


def main():
    runs, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    # Each plot is drawn when its run is there (tools/run_validation.sh makes them all).
    if os.path.exists(os.path.join(runs, "still-water-2d")):
        still_water(runs, out)
    if os.path.exists(os.path.join(runs, "lobovsky-h30")):
        dambreak(runs, out)
    if os.path.exists(os.path.join(runs, "poiseuille-2d")):
        poiseuille(runs, out)
    channel(runs, out, "channel-2d", 0.02)
    channel(runs, out, "channel-3d-coarse", 1 / 12, width=1.0, window=(2, 20))
    channel(runs, out, "channel-3d", 0.05, width=1.0, window=(1, 2.5))


if __name__ == "__main__":
    main()
