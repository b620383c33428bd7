"""Where along a towed hull its lift acts: the boundary particles' pressure force (the force that
floats the hull in the run) against the fluid's pressure at the hull's surface (hull_surface.csv,
the footprint's pressure: docs/towing-tank.md), per unit length from the transom, averaged over the
run's snapshots in a time window (docs/validation.md, "Where the lift acts").

    MPLBACKEND=Agg /usr/bin/python3 tools/hull_lift_distribution.py RUN_DIR... [--from T] [--out PNG] [--labels "A;B"]

Each RUN_DIR is one resistance run of a `froude tow` output (OUT/runs/V...-dp...). The particles' force
is summed here from the snapshots with the step's pressure term, -m_b m_f (p_b + p_f) / (rho_b rho_f)
grad W (Wendland kernel; the artificial viscosity's share, about 2 % of the lift, is left out), over
the hull's particles: the boundary particles above the tank floor (z > 0; the floor's layers lie
below it). Distances from the transom: body axes for the surface, the hull particles' aftmost
extent plus dp/2 for the particles (the trim's cosine, above 0.99, is neglected).
"""
import argparse
import csv
import math
import os
import re
import sys

import numpy as np
from scipy.spatial import cKDTree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vtp_read import read_vtp  # noqa: E402

BIN_M = 0.05


def case_number(text, key, default=None):
    m = re.search(r"\b" + key + r":\s*([-+0-9.eE]+)", text)
    if m:
        return float(m.group(1))
    if default is None:
        raise SystemExit(f"case.yaml: no {key}")
    return default


def snapshots(run, t_from):
    pvd = open(os.path.join(run, "snapshots", "particles.pvd")).read()
    out = [(float(t), f) for t, f in re.findall(r'timestep="([-+0-9.eE]+)"[^>]*file="([^"]+)"', pvd)]
    chosen = [os.path.join(run, "snapshots", f) for t, f in out if t >= t_from - 1e-9]
    if not chosen:
        raise SystemExit(f"{run}: no snapshot at or after t = {t_from} s")
    return chosen


def particle_lift(path, dp, h, rho0):
    """Per hull particle: distance from the transom (m) and the pressure force's vertical part (N);
    the transom's x in the tank."""
    d = read_vtp(path)
    pos, kind = d["position"], d["type"]
    p, rho = d["pressure"].astype(float), d["density"].astype(float)
    hull = np.where((kind == 1) & (pos[:, 2] > 0.0))[0]
    fluid = np.where(kind == 0)[0]
    if len(hull) == 0:
        raise SystemExit(f"{path}: no hull particles (boundary particles above z = 0)")
    m = rho0 * dp ** 3
    alpha = 21.0 / (16.0 * math.pi * h ** 3)
    tree = cKDTree(pos[fluid])
    fz = np.zeros(len(hull))
    for k, near in enumerate(tree.query_ball_point(pos[hull], 2.0 * h)):
        if not near:
            continue
        j = fluid[np.asarray(near)]
        r = pos[hull[k]] - pos[j]
        dist = np.maximum(np.linalg.norm(r, axis=1), 1e-12)
        q = dist / h
        dw = alpha / h * (-5.0 * q * (1.0 - 0.5 * q) ** 3)  # dW/dr, Wendland C2 in 3-D
        c = -m * m * (p[hull[k]] + p[j]) / (rho[hull[k]] * rho[j]) * dw / dist
        fz[k] = (c * r[:, 2]).sum()
    transom = pos[hull, 0].max() + 0.5 * dp  # the bow points to -x in the tank
    return transom - pos[hull, 0], fz, transom


def surface_lift(run):
    xs, fz = [], []
    with open(os.path.join(run, "hull_surface.csv")) as f:
        for r in csv.DictReader(f):
            xs.append(float(r["x_m"]))
            fz.append(-float(r["pressure_Pa"]) * float(r["nz"]) * float(r["area_m2"]))
    return np.array(xs), np.array(fz)


def tow_row(run):
    """The tow's results.csv row for this run (the folder two levels up), or None."""
    top = os.path.dirname(os.path.dirname(os.path.abspath(run)))
    name = os.path.basename(os.path.abspath(run))
    try:
        with open(os.path.join(top, "results.csv")) as f:
            for r in csv.DictReader(f):
                if name.startswith(f"V{float(r['speed_mps']):.4f}-dp{float(r['dp_m']):g}"):
                    return r
    except OSError:
        pass
    return None


def measure(run, t_from):
    """The run's lift per bin from its particles (snapshot mean) and from its surface pressure."""
    text = open(os.path.join(run, "case.yaml")).read()
    dp = case_number(text, "dp")
    if "kernel: wendland" not in text:
        raise SystemExit(f"{run}/case.yaml: this tool sums the Wendland kernel only")
    h = case_number(text, "h_over_dp") * dp
    rho0 = case_number(text, "rho0", 1000.0)
    cog_x = float(re.search(r"^\s*cog:\s*\[([^,\]]+)", text, re.M).group(1))  # the body's, tank axes
    files = snapshots(run, t_from)
    edges = np.arange(-BIN_M, 1.6 + BIN_M, BIN_M)
    m = {"run": run, "edges": edges, "part": np.zeros(len(edges) - 1), "total": 0.0, "moment": 0.0, "cog": 0.0}
    for path in files:
        xs, fz, transom = particle_lift(path, dp, h, rho0)
        m["cog"] += (transom - cog_x) / len(files)
        m["part"] += np.histogram(xs, edges, weights=fz)[0] / len(files)
        m["total"] += fz.sum() / len(files)
        m["moment"] += (fz * xs).sum() / len(files)
    sx, sz = surface_lift(run)
    m["surf"] = np.histogram(sx, edges, weights=sz)[0]
    m["surf_total"], m["surf_centre"] = sz.sum(), (sz * sx).sum() / sz.sum()
    m["row"] = tow_row(run)
    print(f"{run}: {len(files)} snapshots from t = {t_from} s; dp {dp} m, h {h:.4g} m; CoG {m['cog']:.3f} m from the transom")
    print(f"lift: particles {m['total']:.2f} N centred {m['moment'] / m['total']:.3f} m from the transom; "
          f"surface pressure {m['surf_total']:.2f} N centred {m['surf_centre']:.3f} m")
    print("| from the transom (m) | particles (N) | surface pressure (N) | particles / surface |")
    print("|---|---|---|---|")
    for lo, fp, fs in zip(edges[:-1], m["part"], m["surf"]):
        if abs(fp) > 0.05 or abs(fs) > 0.05:
            print(f"| {lo:.2f}-{lo + BIN_M:.2f} | {fp:.2f} | {fs:.2f} | {fp / fs if abs(fs) > 1e-9 else float('nan'):.2f} |")
    return m


def draw(ax, m, label):
    edges = m["edges"]
    mid = 0.5 * (edges[:-1] + edges[1:])
    ax.step(mid, m["surf"] / BIN_M, where="mid", color="C1", label=f"fluid's pressure at the surface ({m['surf_total']:.1f} N)")
    ax.step(mid, m["part"] / BIN_M, where="mid", color="C0", label=f"boundary particles' pressure force ({m['total']:.1f} N)")
    ax.axvline(m["moment"] / m["total"], color="C0", ls=":", label="its centre")
    ax.axvline(m["surf_centre"], color="C1", ls=":", label="its centre")
    ax.axvline(m["cog"], color="r", lw=1, label="CoG")
    row = m["row"]
    if row:
        for key, style, name in (("keel_wetted_length_m", "-", "L_K"), ("chine_wetted_length_m", "--", "L_C")):
            ax.axvline(float(row[key]), color="k", ls=style, lw=0.8, label=f"{name} of the run")
            ax.axvline(float(row["savitsky_" + key]), color="grey", ls=style, lw=0.8, label=f"{name}, Savitsky")
        label += f": trim {float(row['trim_deg']):.2f} deg (Savitsky {float(row['savitsky_trim_deg']):.2f})"
    ax.set_xlabel("distance from the transom (m)")
    ax.set_ylabel("lift per unit length (N/m)")
    ax.set_xlim(-0.05, 1.25)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=6)
    ax.set_title(label, fontsize=9)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--from", dest="t_from", type=float, default=1.0, help="window start (s; default 1)")
    ap.add_argument("--out", help="PNG to draw (one panel per run)")
    ap.add_argument("--labels", default="", help="the panels' titles, separated by ';'")
    a = ap.parse_args()
    labels = a.labels.split(";") if a.labels else []
    ms = [measure(r, a.t_from) for r in a.runs]
    if not a.out:
        return
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(ms), figsize=(7.0 * len(ms), 4), squeeze=False)
    for k, (ax, m) in enumerate(zip(axes[0], ms)):
        draw(ax, m, labels[k] if k < len(labels) else os.path.basename(os.path.abspath(m["run"])))
    fig.tight_layout()
    fig.savefig(a.out, dpi=100)


if __name__ == "__main__":
    main()
