"""Resistance, running trim, heave and keel wetted length against dp (docs/validation.md, "The
Fridsma hull against dp"): one line per series of tow output folders at one speed, Savitsky's
values beside. (A tow given three resolutions writes the ITTC grid convergence itself:
convergence.csv; these series join runs made by separate tows.)

    MPLBACKEND=Agg /usr/bin/python3 tools/plot_dp_study.py OUT.png SPEED "DBC free=D1,D2,D3" "mDBC free=..."

The title names the hull from the first folder's results.json (its tow's name).

Each folder is a `froude tow` output (results.csv); its row at SPEED (m/s) is taken. The printed
table is the one in docs/validation.md.
"""
import csv
import json
import sys

import matplotlib.pyplot as plt

QUANTITIES = [("pressure_plus_ittc57_N", "resistance, pressure + ITTC-57 (N)", "savitsky_resistance_N", 1.0),
              ("trim_deg", "running trim (deg)", "savitsky_trim_deg", 1.0),
              ("heave_m", "heave of the CoG (mm)", None, 1000.0),
              ("keel_wetted_length_m", "keel wetted length (m)", "savitsky_keel_wetted_length_m", 1.0)]


def row_at(folder, speed):
    with open(folder + "/results.csv") as f:
        for r in csv.DictReader(f):
            if r["status"] == "finished" and abs(float(r["speed_mps"]) - speed) < 1e-3:
                return r
    raise SystemExit(f"{folder}/results.csv: no finished run at {speed} m/s")


def tow_name(folder):
    try:
        with open(folder + "/results.json") as f:
            return json.load(f).get("name") or "hull"
    except (OSError, ValueError):
        return "hull"


def steps(r):
    """A free run's steps; an equilibrium search's runs (its last run's step counter goes on from the first's)."""
    return f"{r['equilibrium_runs']} runs" if r.get("mode") == "equilibrium" else r["steps"]


def main(out, speed, series):
    fig, axes = plt.subplots(1, len(QUANTITIES), figsize=(4.2 * len(QUANTITIES), 4))
    ref = None
    hull_name = tow_name(series[0].split("=", 1)[1].split(",")[0])
    print("| series | dp (m) | resistance (N) | trim (deg) | heave (mm) | L_K (m) | settled at (s) | steps (a search: runs) |")
    print("|---|---|---|---|---|---|---|---|")
    for k, spec in enumerate(series):
        label, folders = spec.split("=", 1)
        rows = sorted((row_at(f, speed) for f in folders.split(",")), key=lambda r: float(r["dp_m"]))
        dps = [float(r["dp_m"]) for r in rows]
        for r in rows:
            print(f"| {label} | {float(r['dp_m']):.3f} | "
                  f"{float(r['pressure_plus_ittc57_N']):.2f} | {float(r['trim_deg']):.2f} | "
                  f"{1000 * float(r['heave_m']):.1f} | {float(r['keel_wetted_length_m']):.3f} | {float(r['settling_time_s']):.2f} | {steps(r)} |")
        for ax, (key, name, _, scale) in zip(axes, QUANTITIES):
            ax.plot(dps, [scale * float(r[key]) for r in rows], "os^Dv"[k % 5] + "-", color=f"C{k}", label=label)
        ref = rows[0]
    for ax, (key, name, sav, scale) in zip(axes, QUANTITIES):
        if sav and ref:
            ax.axhline(scale * float(ref[sav]), color="k", ls="--", lw=2, label="Savitsky (1964)")
        ax.set_xlabel("dp (m)")
        ax.set_ylabel(name)
        ax.invert_xaxis()  # finer to the right
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle(f"The {hull_name[:1].upper() + hull_name[1:]} hull at {speed} m/s against the particle spacing (finer to the right)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=100)


if __name__ == "__main__":
    if len(sys.argv) < 4:
        raise SystemExit(__doc__)
    main(sys.argv[1], float(sys.argv[2]), sys.argv[3:])
