#!/usr/bin/env python3
"""Plots of a `froude tow` results folder: resistance, trim and heave against Froude number (a line
per dp, Savitsky beside), the time series of every run with the averaging window shaded, the SPH
hydrostatic test and the grid convergence; per resistance run, the hull bottom seen from below
coloured by pressure with the wetted region and the stagnation line, a top view of the free
surface and the spray coloured by height, and a perspective view of them.
Usage: plot_tow.py DIR (writes DIR/plots/*.png).
Run with /usr/bin/python3 and MPLBACKEND=Agg (Debian's matplotlib)."""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def num(row, key):
    try:
        return float(row[key])
    except (KeyError, ValueError, TypeError):
        return float("nan")


def columns(path):
    rows = read_csv(path)
    if not rows:
        return {}
    return {k: [num(r, k) for r in rows] for k in rows[0]}


def against_fr(rows, out, key, sav_key, label, scale=1.0):
    fig, ax = plt.subplots(figsize=(6, 4))
    dps = sorted({num(r, "dp_m") for r in rows}, reverse=True)
    for dp in dps:
        rs = sorted((r for r in rows if num(r, "dp_m") == dp and r["status"] == "finished"),
                    key=lambda r: num(r, "froude_number"))
        if rs:
            ax.plot([num(r, "froude_number") for r in rs], [scale * num(r, key) for r in rs], "o-",
                    label=f"SPH dp = {dp:g} m")
    if sav_key:
        sv = sorted({(num(r, "froude_number"), num(r, sav_key)) for r in rows})
        ax.plot([a for a, _ in sv], [scale * b for _, b in sv], "k--", label="Savitsky (1964)")
    ax.set_xlabel("Froude number V / sqrt(g L_WL)")
    ax.set_ylabel(label)
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def time_series(d, info, out):
    runs = [r for r in info.get("runs", []) if r.get("status") == "finished"]
    if not runs:
        return
    t0, t1 = info.get("window", [None, None])
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    for r in runs:
        rd = os.path.join(d, "runs", r["id"])
        j = columns(os.path.join(rd, "joints", "rig.csv"))
        b = columns(os.path.join(rd, "bodies", "hull.csv"))
        if not j or not b:
            continue
        lab = f"V {r['speed_mps']:.3g} m/s, dp {r['dp_m']:g} m"
        axes[0].plot(j["time_s"], [-x for x in j["fx_N"]], lw=0.8, label=lab)
        trim0 = info["hull"]["static_trim_deg"]
        axes[1].plot(b["time_s"], [trim0 + p for p in b["pitch_deg"]], lw=0.8)
        z0 = b["z_m"][0]
        axes[2].plot(b["time_s"], [1000 * (z - z0) for z in b["z_m"]], lw=0.8)
    for ax, lab in zip(axes, ["resistance (N)", "trim (deg, bow up)", "CoG rise from start (mm)"]):
        if t0 is not None:
            ax.axvspan(t0, t1, color="0.85", zorder=0)
        ax.set_ylabel(lab)
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=7)
    axes[2].set_xlabel("time (s); shaded: averaging window")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def hydrostatic(d, info, out):
    rows = info.get("hydrostatic", [])
    if not rows:
        return
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    for h in rows:
        rd = os.path.join(d, "runs", f"hydrostatic-dp{h['dp_m']:g}")
        b = columns(os.path.join(rd, "bodies", "hull.csv"))
        if not b:
            continue
        z0 = b["z_m"][0]
        trim0 = info["hull"]["static_trim_deg"]
        weight = info["hull"]["mass_kg"] * 9.81
        lab = f"dp {h['dp_m']:g} m"
        axes[0].plot(b["time_s"], [1000 * (z - z0) for z in b["z_m"]], lw=0.8, label=lab)
        axes[1].plot(b["time_s"], [trim0 + p for p in b["pitch_deg"]], lw=0.8)
        axes[2].plot(b["time_s"], [f - weight for f in b["fz_N"]], lw=0.8)
    axes[1].axhline(info["hull"]["static_trim_deg"], color="k", ls="--", lw=0.8, label="mesh hydrostatics")
    axes[0].axhline(0, color="k", ls="--", lw=0.8)
    axes[2].axhline(0, color="k", ls="--", lw=0.8)
    for ax, lab in zip(axes, ["static sinkage (mm)", "static trim (deg)", "net vertical force (N)"]):
        ax.set_ylabel(lab)
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=7)
    axes[1].legend(fontsize=7)
    axes[2].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def convergence(rows, out):
    rs = [r for r in rows if r["status"] == "finished"]
    speeds = sorted({num(r, "speed_mps") for r in rs})
    if len({num(r, "dp_m") for r in rs}) < 2:
        return
    fig, ax = plt.subplots(figsize=(6, 4))
    for v in speeds:
        pts = sorted((num(r, "dp_m"), num(r, "reported_resistance_N")) for r in rs if num(r, "speed_mps") == v)
        ax.plot([p for p, _ in pts], [x for _, x in pts], "o-", label=f"V = {v:.3g} m/s")
    ax.set_xlabel("dp (m)")
    ax.set_ylabel("resistance (N)")
    ax.set_xlim(left=0)
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def run_planing(info, run_id):
    for r in info.get("runs", []):
        if r.get("id") == run_id:
            return r.get("planing")
    return None


def bottom_view(run_dir, pl, out, title):
    rows = [r for r in read_csv(os.path.join(run_dir, "hull_surface.csv")) if r["bottom"] == "1"]
    if not rows:
        return
    x = [num(r, "x_m") for r in rows]
    y = [num(r, "y_m") for r in rows]
    wet = [num(r, "wet_fraction") >= 0.5 for r in rows]
    p = [num(r, "dynamic_pressure_Pa") for r in rows]
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.scatter([a for a, w in zip(x, wet) if not w], [b for b, w in zip(y, wet) if not w], s=2, c="0.85", label="dry")
    sc = ax.scatter([a for a, w in zip(x, wet) if w], [b for b, w in zip(y, wet) if w], s=3,
                    c=[q for q, w in zip(p, wet) if w], cmap="viridis", label="wetted")
    fig.colorbar(sc, ax=ax, label="mean hydrodynamic pressure (Pa)")
    st = read_csv(os.path.join(run_dir, "stagnation.csv"))
    if st:
        sx = [num(r, "x_m") for r in st]
        sy = [num(r, "abs_y_m") for r in st]
        ax.plot(sx + sx, sy + [-v for v in sy], "r.", ms=4, label="pressure maxima (buttocks)")
    if pl and pl.get("stagnation_keel_x_m") is not None and pl.get("stagnation_slope") is not None:
        # x forward of the transom in the json; the map's x is the hull frame's (transom at its min x).
        x_t = min(x)
        reach = pl["stagnation_reach_m"]
        xk = x_t + pl["stagnation_keel_x_m"]
        xr = xk + pl["stagnation_slope"] * reach
        ax.plot([xr, xk, xr], [-reach, 0, reach], "r-", lw=1.5, label="stagnation line (spray root)")
    ax.set_xlabel("x forward of the transom (m)")
    ax.set_ylabel("y (m), seen from below")
    ax.invert_yaxis()
    ax.set_aspect("equal")
    ax.legend(loc="lower left", fontsize=7)
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def spray_views(run_dir, out_top, out_3d, title):
    rows = read_csv(os.path.join(run_dir, "spray.csv"))
    hull = [r for r in read_csv(os.path.join(run_dir, "hull_surface.csv")) if r["chine"] == "1" or r["keel"] == "1"]
    if not rows:
        return
    x = [num(r, "x_m") for r in rows]
    y = [num(r, "y_m") for r in rows]
    z = [num(r, "above_calm_m") for r in rows]
    cls = [int(num(r, "class")) for r in rows]
    fig, ax = plt.subplots(figsize=(8, 5))
    sc = ax.scatter(x, y, s=2, c=z, cmap="coolwarm", vmin=-max(map(abs, z)), vmax=max(map(abs, z)))
    fig.colorbar(sc, ax=ax, label="height above the calm water (m)")
    for k, mk, lab in ((1, "^", "whisker spray"), (2, "s", "main spray")):
        xs = [a for a, c in zip(x, cls) if c == k]
        if xs:
            ax.scatter(xs, [b for b, c in zip(y, cls) if c == k], s=6, facecolors="none", edgecolors="k",
                       marker=mk, linewidths=0.3, label=lab)
    if hull:
        ax.plot([num(r, "x_m") for r in hull], [num(r, "y_m") for r in hull], ",", color="0.3")
    edge = read_csv(os.path.join(run_dir, "spray_edge.csv"))
    if edge:
        x_t = min(num(r, "x_m") for r in hull) if hull else 0.0
        ex = [x_t + num(r, "x_m") for r in edge]
        ey = [num(r, "abs_y_m") for r in edge]
        ax.plot(ex, ey, "r-", lw=1, label="spray edge")
        ax.plot(ex, [-v for v in ey], "r-", lw=1)
    ax.set_xlabel("x forward of the transom (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal")
    ax.legend(loc="lower left", fontsize=7)
    ax.set_title(title + ": free surface and spray from above", fontsize=9)
    fig.tight_layout()
    fig.savefig(out_top, dpi=120)
    plt.close(fig)
    fig = plt.figure(figsize=(8, 5))
    ax = fig.add_subplot(projection="3d")
    zh = [num(r, "z_m") for r in rows] # hull frame, as the hull's keel and chines
    ax.scatter(x, y, zh, s=1, c=z, cmap="coolwarm")
    if hull:
        ax.scatter([num(r, "x_m") for r in hull], [num(r, "y_m") for r in hull], [num(r, "z_m") for r in hull],
                   s=1, c="0.3")
    ax.view_init(elev=25, azim=-125)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m, hull frame); colour: height above calm")
    ax.set_title(title + ": spray in perspective (cf. seed Fig. 7)", fontsize=9)
    fig.tight_layout()
    fig.savefig(out_3d, dpi=120)
    plt.close(fig)


def main():
    d = sys.argv[1]
    p = os.path.join(d, "plots")
    os.makedirs(p, exist_ok=True)
    rows = read_csv(os.path.join(d, "results.csv"))
    with open(os.path.join(d, "results.json")) as f:
        info = json.load(f)
    if rows:
        against_fr(rows, os.path.join(p, "resistance.png"), "reported_resistance_N", "savitsky_resistance_N",
                   "resistance (N), by the resistance model")
        against_fr(rows, os.path.join(p, "trim.png"), "trim_deg", "savitsky_trim_deg", "running trim (deg)")
        against_fr(rows, os.path.join(p, "heave.png"), "heave_m", None, "CoG heave (mm)", 1000.0)
        convergence(rows, os.path.join(p, "convergence.png"))
    time_series(d, info, os.path.join(p, "time_series.png"))
    hydrostatic(d, info, os.path.join(p, "hydrostatic.png"))
    for r in info.get("runs", []):
        pl = r.get("planing")
        if r.get("status") != "finished" or not pl:
            continue
        rd = os.path.join(d, "runs", r["id"])
        title = (f"{r['id']}: L_K {pl['keel_wetted_length_m']:.3f} m, L_C {pl['chine_wetted_length_m']:.3f} m, "
                 f"lambda {pl['lambda']:.2f}")
        bottom_view(rd, pl, os.path.join(p, f"{r['id']}-bottom.png"), title)
        spray_views(rd, os.path.join(p, f"{r['id']}-spray-top.png"), os.path.join(p, f"{r['id']}-spray-3d.png"), r["id"])


if __name__ == "__main__":
    main()
