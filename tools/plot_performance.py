"""Bar chart of docs/performance.md: particle-steps/s of the two DualSPHysics twins on each
instruction set and thread count, from the table bench/run_benchmarks.sh prints, beside the
DualSPHysics v5.4 ranges (docs/performance.md) and the 3x targets.
Usage: /usr/bin/python3 tools/plot_performance.py TABLE.txt OUT.png"""
import re
import sys

import matplotlib.pyplot as plt

table, out = sys.argv[1], sys.argv[2]
# DualSPHysics v5.4, Symplectic, same cases and machine type: threads -> (low, high).
DSPH = {"dambreak-2d-dsph": {2: (1.15, 1.60), 1: (0.68, 0.86)},
        "dambreak-3d-dsph": {2: (0.17, 0.27), 1: (0.14, 0.14)}}
TARGET = {"dambreak-2d-dsph": 4.5, "dambreak-3d-dsph": 0.8}
ROW = re.compile(r"^(\S+)\s+(avx512|avx2|generic)\s+(\d)\s+([\d.]+) M\s+\(([\d.]+)-([\d.]+)\)")

rows = {}
for line in open(table):
    m = ROW.match(line)
    if m:
        rows.setdefault(m[1], []).append((m[2], int(m[3]), float(m[4]), float(m[5]), float(m[6])))

fig, axes = plt.subplots(1, len(rows), figsize=(6 * len(rows), 4.2))
for ax, (case, rs) in zip(axes if len(rows) > 1 else [axes], rows.items()):
    labels, med, lo, hi, colours = [], [], [], [], []
    for threads in (2, 1):
        low, high = DSPH[case][threads]
        labels.append(f"DualSPHysics\n{threads} thr")
        med.append((low + high) / 2), lo.append(low), hi.append(high), colours.append("0.6")
        for isa, t, m, a, b in rs:
            if t == threads:
                labels.append(f"{isa}\n{t} thr")
                med.append(m), lo.append(a), hi.append(b)
                colours.append({"avx512": "C0", "avx2": "C1", "generic": "C2"}[isa])
    x = range(len(labels))
    ax.bar(x, med, color=colours, yerr=[[m - l for m, l in zip(med, lo)], [h - m for m, h in zip(med, hi)]],
           capsize=3)
    ax.axhline(TARGET[case], color="k", ls="--", lw=1, label=f"target {TARGET[case]} M (3 x DualSPHysics, 2 threads)")
    ax.set_xticks(list(x), labels, fontsize=7)
    ax.set_ylabel("particle-steps/s (millions)")
    ax.set_title(f"{case}\nfroude: median and range of 3 runs; DualSPHysics v5.4: range", fontsize=10)
    ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(out, dpi=110)
print(f"wrote {out}")
