"""The resistance models against Savitsky (docs/validation.md, "Wetted footprint"): for each tow
output folder given as LABEL=DIR, the rig's reaction (SPH) and the footprint's pressure plus ITTC-57
friction against speed, Savitsky's resistance beside; and the running trim.

    MPLBACKEND=Agg /usr/bin/python3 tools/plot_footprint.py OUT.png "DBC=/tmp/sv_d" "mDBC=/tmp/sv_m"
"""
import csv
import sys

import matplotlib.pyplot as plt


def rows(folder):
    with open(folder + "/results.csv") as f:
        return [r for r in csv.DictReader(f) if r["status"] == "finished"]


def main(out, runs):
    fig, (ax_r, ax_t) = plt.subplots(1, 2, figsize=(11, 4.2))
    markers = "osD^v"
    savitsky = None
    for k, spec in enumerate(runs):
        label, folder = spec.split("=", 1)
        rs = rows(folder)
        v = [float(r["speed_mps"]) for r in rs]
        m = markers[k % len(markers)]
        ax_r.plot(v, [float(r["resistance_N"]) for r in rs], m + ":", color=f"C{k}", label=f"{label}: rig reaction (sph)")
        ax_r.plot(v, [float(r["pressure_plus_ittc57_N"]) for r in rs], m + "-", color=f"C{k}",
                  label=f"{label}: pressure + ITTC-57 on the footprint")
        ax_t.plot(v, [float(r["trim_deg"]) for r in rs], m + "-", color=f"C{k}", label=label)
        savitsky = (v, [float(r["savitsky_resistance_N"]) for r in rs], [float(r["savitsky_trim_deg"]) for r in rs])
    if savitsky:
        ax_r.plot(savitsky[0], savitsky[1], "k--", lw=2, label="Savitsky (1964)")
        ax_t.plot(savitsky[0], savitsky[2], "k--", lw=2, label="Savitsky (1964)")
    ax_r.set_xlabel("V (m/s)")
    ax_r.set_ylabel("resistance (N)")
    ax_r.set_ylim(bottom=min(0, ax_r.get_ylim()[0]))
    ax_r.legend(fontsize=7)
    ax_t.set_xlabel("V (m/s)")
    ax_t.set_ylabel("running trim (deg)")
    ax_t.axhline(0, color="0.7", lw=0.8)
    ax_t.legend(fontsize=8)
    fig.suptitle("Fridsma hull, dp 0.04 m (1.5 particles in the draft), 3 s runs")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
