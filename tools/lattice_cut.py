#!/usr/bin/env python3
"""Where the lattice cuts the hull (docs/validation.md, "The equilibrium search under mDBC, and the
lattice under the hull").

  lattice_cut.py shift CAPTIVE_RUN OUT_DIR DP   write OUT_DIR/s0, s1: the captive run's case with the
        hull (CoG, rig) moved dp/3 and 2 dp/3 downstream, each continuing the previous one's flow
        for 1 s (held); run them with `froude run OUT_DIR/sK/case.yaml -o OUT_DIR/sK`
  lattice_cut.py plot RUNS_DIR IMG_DIR [NAME]    the table and IMG_DIR/NAME (default
        fridsma-lattice-cut.png) from RUNS_DIR/{captive,shift}-{mdbc,dbc,mdbc-conforming} and
        RUNS_DIR/free[-conforming]-dpDP-bowB, whichever are there (tools/run_lattice_cut.sh)
"""
import csv
import glob
import os
import re
import sys


def shift_cases(captive, out, dp):
    text = open(os.path.join(captive, "case.yaml")).read()
    hull = os.path.abspath(os.path.join(captive, "../../hull.stl"))
    end = float(re.search(r"end_time: ([0-9.eE+-]+)", text).group(1))
    prev = os.path.abspath(captive)
    for k, dx in enumerate([dp / 3, 2 * dp / 3]):
        move = lambda m: f"{m.group(1)}[{float(m.group(2)) + dx:.10g}, "
        t = re.sub(r"(translate: )\[([0-9.eE+-]+), ", move, text)
        t = re.sub(r"(cog: )\[([0-9.eE+-]+), ", move, t)
        t = re.sub(r"(type: slider_hinge, body: hull, point: )\[([0-9.eE+-]+), ", move, t)
        t = re.sub(r"mesh: .*", f"mesh: {hull}", t)
        t = re.sub(r"end_time: [0-9.eE+-]+", f"end_time: {end + k + 1:.10g}", t)
        t = re.sub(r"hold: [0-9.eE+-]+", "hold: 1000", t)
        t += f"continue_from: {prev}\n"
        d = os.path.join(out, f"s{k}")
        os.makedirs(d, exist_ok=True)
        open(os.path.join(d, "case.yaml"), "w").write(t)
        prev = os.path.abspath(d)


def window_means(run):
    """Lift, moment about the CoG, force along x: the last half of a continued run, 1 s on from rest."""
    rows = list(csv.DictReader(open(os.path.join(run, "bodies/hull.csv"))))
    t0 = float(rows[0]["time_s"])
    start = t0 + (1.0 if t0 == 0 else 0.5)
    sel = [r for r in rows if float(r["time_s"]) >= start]
    mean = lambda k: sum(float(r[k]) for r in sel) / len(sel)
    return mean("fz_N"), mean("my_Nm"), mean("fx_N")


def results_row(tow):
    rows = list(csv.DictReader(open(os.path.join(tow, "results.csv"))))
    return rows[-1]


NAMES = {"mdbc": "mDBC (gradient clone)", "dbc": "DBC", "mdbc-conforming": "mDBC, particles along the surface"}


def plot(runs, img, name="fridsma-lattice-cut.png"):
    captive = {}
    print("| boundary | x shift | lift (N) | moment about the CoG (N m) | force along the current (N) |")
    print("|---|---|---|---|---|")
    for b in NAMES:
        first = glob.glob(os.path.join(runs, f"captive-{b}/runs/V*"))
        if not first:
            continue
        series = [window_means(first[0])]
        series += [window_means(os.path.join(runs, f"shift-{b}", f"s{k}")) for k in range(2)]
        captive[b] = series
        for k, (fz, my, fx) in enumerate(series):
            print(f"| {b} | {k}/3 dp | {fz:.1f} | {my:+.2f} | {fx:.2f} |")
    free = {}
    for d in sorted(glob.glob(os.path.join(runs, "free*-dp*-bow*"))):
        m = re.search(r"free(-conforming)?-dp([0-9.]+)-bow([0-9.]+)$", d)
        if not m or not os.path.exists(os.path.join(d, "results.csv")):
            continue
        r = results_row(d)
        key = (float(m.group(2)), "particles along the surface" if m.group(1) else "lattice")
        free.setdefault(key, []).append((float(m.group(3)), float(r["trim_deg"]), 1000 * float(r["heave_m"]),
                                         float(r["reported_resistance_N"])))
    print("| free, dp (m) | particles | bow behind the inlet (m) | trim (deg) | heave (mm) | resistance (N) |")
    print("|---|---|---|---|---|---|")
    for (dp, layout), pts in sorted(free.items()):
        for bow, trim, heave, res in pts:
            print(f"| {dp} | {layout} | {bow:.4f} | {trim:.2f} | {heave:.1f} | {res:.2f} |")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.8))
    for b, series in captive.items():
        x = [0, 1 / 3, 2 / 3]
        ax[0].plot(x, [s[0] for s in series], "o-", label=NAMES[b])
        ax[1].plot(x, [s[1] for s in series], "o-", label=NAMES[b])
    ax[0].axhline(7.0 * 9.81, color="k", lw=0.8, ls="--", label="weight")
    ax[0].set(xlabel="captive hull moved downstream (dp)", ylabel="lift (N)", title="held at 2.55 deg, 34.6 mm")
    ax[1].axhline(0, color="k", lw=0.8)
    ax[1].set(xlabel="captive hull moved downstream (dp)", ylabel="pitch moment about the CoG (N m)")
    for (dp, layout), pts in sorted(free.items()):
        bow0 = min(p[0] for p in pts)
        ax[2].plot([(p[0] - bow0) / dp for p in sorted(pts)], [p[1] for p in sorted(pts)], "o-",
                   label=f"free, dp {dp} m, {layout}")
    ax[2].axhline(4.437, color="k", lw=0.8, ls="--", label="Savitsky")
    ax[2].set(xlabel="free hull started downstream (dp)", ylabel="running trim (deg)")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    fig.suptitle("Fridsma hull, 4.49 m/s: where the lattice cuts the hull (dp 0.028 m unless said)")
    fig.tight_layout()
    os.makedirs(img, exist_ok=True)
    fig.savefig(os.path.join(img, name), dpi=110)


if __name__ == "__main__":
    if len(sys.argv) == 5 and sys.argv[1] == "shift":
        shift_cases(sys.argv[2], sys.argv[3], float(sys.argv[4]))
    elif len(sys.argv) in (4, 5) and sys.argv[1] == "plot":
        plot(*sys.argv[2:])
    else:
        sys.exit(__doc__)
