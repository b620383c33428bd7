#!/usr/bin/env python3
"""Scaling model of froude's partitioned runs (docs/performance.md "Many ranks").

A step on P ranks takes  t = t_compute + t_halo + t_reduce  with
  t_compute = (N / P) / rate                       the rank's own particles at its rate
  t_halo    = m * latency + ghosts * b / bandwidth  m messages per step, b bytes per ghost per step
  t_reduce  = a * latency * ceil(log2 P)            a global maxima per step (tree all-reduce)
ghosts = 2 * (N / columns) for an interior slab (one cell column on each side). The measured
inputs (bytes per ghost, messages and reductions per step) come from `froude bench` on this
machine (bench/mpi_bench.sh); the rates and interconnects are stated, not measured.
Usage: /usr/bin/python3 tools/mpi_scaling_model.py
"""
import math

BYTES_PER_GHOST = 84.0   # measured: 1.25 MB/step over 14,896 ghosts (3-D twin, 2 ranks)
MESSAGES = 4             # measured: 2 exchanges (refresh + re-sort) x 2 neighbours per step
REDUCTIONS = 8           # global maxima per Symplectic step (dt terms x 2 passes, skin, instability)

LINKS = {  # bandwidth (bytes/s), latency (s)
    "NVLink 4 (H100, in a node)": (450e9, 3e-6),
    "InfiniBand NDR 400 Gb/s": (50e9, 1.5e-6),
    "InfiniBand HDR 200 Gb/s": (25e9, 1.5e-6),
    "100 Gb Ethernet (RoCE)": (12.5e9, 5e-6),
}


def step_time(n, columns, ranks, rate, link):
    bw, lat = LINKS[link]
    own = n / ranks
    ghosts = 0 if ranks == 1 else min(2.0, ranks - 1) * n / columns
    t_c = own / rate
    t_h = 0 if ranks == 1 else MESSAGES * lat + ghosts * BYTES_PER_GHOST / bw
    t_r = REDUCTIONS * lat * math.ceil(math.log2(ranks)) if ranks > 1 else 0
    return t_c, t_h + t_r, ghosts / own


def fmt_h(s):
    return f"{s / 3600:.2f} h" if s >= 3600 else f"{s / 60:.1f} min"


def worked_example():
    # The seed's finest run as froude plans it: C1 at 7 m/s, dp 0.006 m (`froude tow tows/c1.yaml
    # --plan`): 24.0 M particles in the half tank, 1.613e5 steps; the tank is 5.33 m long in cells
    # of 1.04 x 4 dp = 0.02496 m: 213 columns.
    n, steps, columns = 24.0e6, 1.613e5, 213
    print("Worked example: C1, 7 m/s, dp 0.006 m (24.0 M particles, 161,300 steps, 213 cell columns)\n")
    for label, rate, link_in, link_out, per_node in [
        ("GPUs (6.9e8 particle-steps/s each, the device backend's target; not measured)", 6.9e8,
         "NVLink 4 (H100, in a node)", "InfiniBand NDR 400 Gb/s", 8),
        ("CPU nodes (2 x 32 cores at 1.13e6 particle-steps/s per core, measured here per core)", 64 * 1.13e6,
         "InfiniBand HDR 200 Gb/s", "InfiniBand HDR 200 Gb/s", 1),
    ]:
        print(f"{label}\n")
        print("| ranks | particles per rank | ghosts / owned | compute per step | halo + reductions | efficiency | wall time |")
        print("|---|---|---|---|---|---|---|")
        for ranks in [1, 2, 4, 8, 16, 32, 64, 128, 212]:
            link = link_in if ranks <= per_node else link_out
            t_c, t_x, frac = step_time(n, columns, ranks, rate, link)
            eff = t_c / (t_c + t_x)
            print(f"| {ranks} | {n / ranks / 1e6:.3g} M | {frac * 100:.1f} % | {t_c * 1e3:.3g} ms | "
                  f"{t_x * 1e3:.3g} ms | {eff * 100:.0f} % | {fmt_h(steps * (t_c + t_x))} |")
        print()


def weak_scaling():
    # Weak scaling: 3 M particles per rank (the C1 dp 0.012 run per GPU), the tank lengthened with
    # the rank count so that every slab keeps 20 columns (ghosts 10 % of the owned).
    print("Weak scaling: 3 M particles and 20 cell columns per rank (tank grows in x)\n")
    print("| nodes | ranks | link | step time | efficiency |")
    print("|---|---|---|---|---|")
    for nodes in [1, 2, 4, 8, 16, 32, 64]:
        for per_node, rate, name in [(8, 6.9e8, "8 GPUs per node")]:
            ranks = nodes * per_node
            link = "NVLink 4 (H100, in a node)" if nodes == 1 else "InfiniBand NDR 400 Gb/s"
            n, columns = 3e6 * ranks, 20 * ranks
            t_c, t_x, _ = step_time(n, columns, ranks, rate, link)
            print(f"| {nodes} | {ranks} | {link} | {(t_c + t_x) * 1e3:.3g} ms | {t_c / (t_c + t_x) * 100:.0f} % |")
    print()


if __name__ == "__main__":
    worked_example()
    weak_scaling()
