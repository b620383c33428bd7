"""The 2-D planing flat plate (docs/validation.md "The 2-D planing plate"): cases, analysis, plots.

    planing_plate.py case OUT_DIR --trim-deg 10 --per-draft 3 [--boundary mdbc] [--slip free_slip]
                                  [--froude 1] [--still] [--reference-speed U]
    froude run OUT_DIR/case.yaml -o OUT_DIR
    planing_plate.py analyse OUT_DIR [OUT_DIR ...] > results.csv
    planing_plate.py table results.csv                   (the markdown table of docs/validation.md)
    planing_plate.py plot results.csv IMG_DIR [--profiles OUT_DIR ...]

A flat plate held still at trim tau in a stream U = F sqrt(g l) (F = 1 by default) over deep water (half the plate's
wave length deep; inlet, outlet and a floor moving with the stream, so no boundary layer grows),
its trailing edge at the depth that the linear planing solution (tools/planing_theory.py) gives
for a wetted length l = 0.1 m.
"Particles in the draft" counts the trailing edge's depth below the stream's level in dp. The plate
starts a wetted depth higher and is lowered into the stream over 3 l / U (no water hammer); the
loads are averaged over the second half of the run (16 to 32 l / U).
"""
import argparse
import csv
import json
import math
import os
import re
import struct
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from planing_theory import reference  # noqa: E402
from vtp_read import read_vtp  # noqa: E402

RHO0, G = 1000.0, 9.81
WETTED = 0.1  # the linear solution's wetted length at the plate's placement (m)
WINDOW = 0.5  # the analysis averages over the second half of the run (16 to 32 l / U)


def write_unit_plate(path):
    """A closed box x in [-1, 0], y in [-0.5, 0.5], z in [0, 1] with outward normals (binary STL)."""
    v = [(x, y, z) for x in (-1.0, 0.0) for y in (-0.5, 0.5) for z in (0.0, 1.0)]
    i = lambda x, y, z: 4 * x + 2 * y + z  # noqa: E731
    quads = [(i(0, 0, 0), i(0, 0, 1), i(0, 1, 1), i(0, 1, 0)), (i(1, 0, 0), i(1, 1, 0), i(1, 1, 1), i(1, 0, 1)),
             (i(0, 0, 0), i(1, 0, 0), i(1, 0, 1), i(0, 0, 1)), (i(0, 1, 0), i(0, 1, 1), i(1, 1, 1), i(1, 1, 0)),
             (i(0, 0, 0), i(0, 1, 0), i(1, 1, 0), i(1, 0, 0)), (i(0, 0, 1), i(1, 0, 1), i(1, 1, 1), i(0, 1, 1))]
    tris = [t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))]
    with open(path, "wb") as f:
        f.write(b"froude unit plate".ljust(80, b"\0"))
        f.write(struct.pack("<I", len(tris)))
        for t in tris:
            p = [np.array(v[k]) for k in t]
            n = np.cross(p[1] - p[0], p[2] - p[0])
            f.write(struct.pack("<3f", *(n / np.linalg.norm(n))))
            for q in p:
                f.write(struct.pack("<3f", *q))
            f.write(b"\0\0")


def layout(trim_deg, per_draft, froude, still=False):
    """Stream, plate and domain for a trim, a number of particles in the trailing edge's draft and
    U / sqrt(g l); `still`: the same plate, tank and times in still water (the stand-off at rest)."""
    tau = math.radians(trim_deg)
    U = froude * math.sqrt(G * WETTED)
    th = reference(WETTED, U)
    draft = th["draft_over_tau_l"] * tau * WETTED
    dp = draft / per_draft
    wave = 2 * math.pi * U**2 / G  # the plate's trailing waves
    H = round(max(0.5 * wave, 1.5 * WETTED) / dp) * dp  # deep: tanh(pi) = 0.996
    x_te = 1.5 * WETTED + WETTED * math.cos(tau)
    return {"trim_deg": trim_deg, "per_draft": per_draft, "froude": froude, "dp": dp, "speed": 0.0 if still else U,
            "depth": H,
            "draft": draft, "trailing_edge": [x_te, H - draft], "plate_length": 2 * WETTED,
            "plate_thickness": max(0.25 * WETTED, 5 * dp), "tank_length": round((x_te + wave) / dp) * dp,
            "lower_by": WETTED * math.sin(tau), "lower_time": 3 * WETTED / U, "end_time": 32 * WETTED / U,
            "theory": th}


def lowering(drop, duration):
    """Velocity rows of a trapezoidal descent by `drop` in `duration` (ramps of a quarter each)."""
    w = drop / (0.75 * duration)
    rows = [(0, 0), (0.25 * duration, -w), (0.75 * duration, -w), (duration, 0)]
    return "[" + ", ".join(f"[{t:.6g}, 0, {v:.6g}]" for t, v in rows) + "]"


def case_text(g, boundary, slip, reference_speed, stl, tow_defaults=False, dry_velocity=None):
    dp, U, H, L, end = g["dp"], g["speed"], g["depth"], g["tank_length"], g["end_time"]
    xte, zte = g["trailing_edge"]
    tau = math.radians(g["trim_deg"])
    top = zte + g["lower_by"] + g["plate_length"] * math.sin(tau) + g["plate_thickness"] + 0.1
    slip_line = f"\n  wall_slip: {slip}" if boundary == "mdbc" else ""
    if boundary == "mdbc" and tow_defaults:  # what froude tow sets under mDBC (towtank/tank_case.cpp)
        slip_line += "\n  mdbc_clone: gradient\n  mdbc_pressure_floor: 0"
    if boundary == "mdbc" and dry_velocity:  # physics.mdbc_dry_velocity (the solver's default: fluid)
        slip_line += f"\n  mdbc_dry_velocity: {dry_velocity}"
    f = lambda v: f"{v:.10g}"  # noqa: E731
    if U > 0:
        tank = f"""  - wall: {{min: [{f(-8 * dp)}, 0], max: [{f(L + 8 * dp)}, {f(H)}], faces: [bottom], layers: 3, velocity: [{f(U)}, 0]}}
  - fluid: {{min: [0, 0], max: [{f(L)}, {f(H)}], velocity: [{f(U)}, 0]}}
open_boundaries:
  - {{name: inlet, point: [0, 0], direction: [1, 0], velocity: {{type: fixed, value: {f(U)}}},
     density: hydrostatic, level: {{type: fixed, z: {f(H)}}}}}
  # the stream is subcritical (U < sqrt(g H)): the outlet holds the level and lets the velocity out
  - {{name: outlet, point: [{f(L)}, 0], direction: [-1, 0], velocity: extrapolated,
     density: hydrostatic, level: {{type: fixed, z: {f(H)}}}}}"""
    else:  # still water: a closed tank of the same size (open boundaries need a stream)
        tank = f"""  - wall: {{min: [0, 0], max: [{f(L)}, {f(H + 0.1)}], faces: [left, right, bottom], layers: 3}}
  - fluid: {{min: [0, 0], max: [{f(L)}, {f(H)}]}}"""
    return f"""# The 2-D planing flat plate (docs/validation.md "The 2-D planing plate"; written by
# tools/planing_plate.py): trim {g['trim_deg']} deg, trailing edge {f(H - zte)} m below the stream's level,
# {g['per_draft']:g} particles in that draft, where the linear solution wets l = {WETTED} m; stream
# {U:.4g} m/s (U / sqrt(g l) = {g['froude']:g}) over {f(H)} m of water.
name: planing-plate-2d
dimensions: 2
dp: {f(dp)}
end_time: {end:.6g}
output_interval: {end / 28:.6g}
domain: {{min: [{f(-8 * dp)}, -0.1], max: [{f(L + 8 * dp)}, {f(top)}]}}
physics:
  kernel: wendland
  h_over_dp: 2.0
  alpha: 0.01
  density_diffusion: fourtakas
  delta: 0.1
  coefsound: 10
  reference_speed: {f(reference_speed or U)}
  reference_depth: {f(H)}
  cfl: 0.2
  boundary: {boundary}{slip_line}
# a splash particle torn below 0.7 rho0 is dropped and counted (summary.json), not the run stopped
guard: {{density_outside_limits: exclude}}
geometry:
{tank}
bodies:
  - name: plate
    mesh: {stl}
    transform:
      - scale: [{f(g['plate_length'])}, 0.2, {f(g['plate_thickness'])}]
      - rotate: {{axis: y, angle_deg: {g['trim_deg']}}}
      - translate: [{f(xte)}, 0, {f(zte + g['lower_by'])}]
    mass: 1.0
    # lowered into the stream by {f(g['lower_by'])} m over {g['lower_time']:.4g} s (no water hammer), then held
    motion: {{series: {lowering(g['lower_by'], g['lower_time'])}}}
floating: {{output_interval: {end / 400:.6g}}}
"""


def cmd_case(a):
    os.makedirs(a.out, exist_ok=True)
    g = layout(a.trim_deg, a.per_draft, a.froude, a.still)
    write_unit_plate(os.path.join(a.out, "plate.stl"))
    with open(os.path.join(a.out, "case.yaml"), "w") as f:
        f.write(case_text(g, a.boundary, a.slip, a.reference_speed, "plate.stl", a.tow_defaults, a.dry_velocity))
    variant = "tow" if a.tow_defaults and a.boundary == "mdbc" else ""
    if a.boundary == "mdbc" and a.dry_velocity == "wall":
        variant += "-drywall"
    g.update(boundary=a.boundary, slip=a.slip if a.boundary == "mdbc" else "", variant=variant)
    json.dump(g, open(os.path.join(a.out, "plate.json"), "w"), indent=1)


def table(path):
    rows = list(csv.DictReader(open(path)))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def plate_frame(g):
    """Trailing edge, the unit vector up the bottom to the leading edge, the bottom's normal into the water."""
    tau = math.radians(g["trim_deg"])
    return np.array(g["trailing_edge"]), np.array([-math.cos(tau), math.sin(tau)]), np.array([-math.sin(tau), -math.cos(tau)])


def snapshots(run, t_from):
    pvd = open(os.path.join(run, "snapshots", "particles.pvd")).read()
    for t, name in re.findall(r'timestep="([^"]+)" part="0" file="([^"]+)"', pvd):
        if float(t) >= t_from:
            yield read_vtp(os.path.join(run, "snapshots", name))


def wendland_2d(r, h):
    q = np.minimum(r / h, 2.0)
    return 7 / (4 * math.pi * h * h) * (1 - q / 2) ** 4 * (2 * q + 1)


def near_wall_profile(run, g, t_from):
    """Over the window, per dp/2 along the bottom from the trailing edge: the nearest fluid centre's
    distance from the surface, and the pressure at the surface as the hull's footprint reads it
    (solver/body_loads.hpp): the Shepard mean over the kernel support of each fluid neighbour's
    pressure carried to the surface point along the hydrostatic balance, where the fluid fills at
    least 5 % of the support (0 elsewhere)."""
    te, t, n = plate_frame(g)
    dp = g["dp"]
    h = 2.0 * dp  # h_over_dp of the case
    s = np.arange(dp / 4, g["plate_length"], dp / 2)
    points = te + s[:, None] * t
    gap, p_sum, count = np.zeros(len(s)), np.zeros(len(s)), 0
    for snap in snapshots(run, t_from):
        fluid = snap["type"] == 0
        pos = snap["position"][fluid][:, [0, 2]]
        r = pos - te
        along, normal = r @ t, r @ n
        near = (normal > -0.5 * dp) & (normal < 2 * h + dp) & (along > -2 * h) & (along < g["plate_length"] + 2 * h)
        pos, along, normal = pos[near], along[near], normal[near]
        p = snap["pressure"][fluid][near]
        rho = snap["density"][fluid][near]
        d = np.linalg.norm(points[:, None, :] - pos[None, :, :], axis=2)
        w = wendland_2d(d, h) * (RHO0 * dp * dp / rho)[None, :]
        carried = p[None, :] + rho[None, :] * G * (pos[None, :, 1] - points[:, None, 1])  # p_j + rho_j g (z_j - z)
        frac = w.sum(axis=1)
        p_sum += np.where(frac >= 0.05, (w * carried).sum(axis=1) / np.maximum(frac, 1e-12), 0.0)
        b = np.clip(np.round((along - dp / 4) / (dp / 2)).astype(int), 0, len(s) - 1)
        nearest = np.full(len(s), 4 * dp)
        inside = (along >= 0) & (along < g["plate_length"])
        np.minimum.at(nearest, b[inside], normal[inside])
        gap += nearest
        count += 1
    return s, gap / max(count, 1), p_sum / max(count, 1), count


def analyse(run):
    g = json.load(open(os.path.join(run, "plate.json")))
    body = table(os.path.join(run, "bodies", "plate.csv"))
    t_from = (1 - WINDOW) * g["end_time"]
    w = body["time_s"] >= t_from
    tau = math.radians(g["trim_deg"])
    te, _, _ = plate_frame(g)
    fx, fz, my = body["fx_N"][w].mean(), body["fz_N"][w].mean(), body["my_Nm"][w].mean()
    normal = fx * math.sin(tau) + fz * math.cos(tau)
    series = body["fx_N"][w] * math.sin(tau) + body["fz_N"][w] * math.cos(tau)
    # the normal force's unsteadiness: the standard deviation of its 0.1 l / U block means over the window
    u_ref = g["froude"] * math.sqrt(G * WETTED)  # the stream's speed (a still-water run keeps its times)
    block = max(1, int(round(0.1 * WETTED / u_ref / (body["time_s"][1] - body["time_s"][0]))))
    blocks = series[: len(series) // block * block].reshape(-1, block).mean(axis=1)
    # the mean's standard error from l / U block means (about the correlation time of the scatter)
    big = series[: len(series) // (10 * block) * 10 * block].reshape(-1, 10 * block).mean(axis=1)
    error = big.std(ddof=1) / math.sqrt(len(big)) / normal
    cog = np.array([body["x_m"][-1], body["z_m"][-1]])
    m_te = my + ((cog - te)[1] * fx - (cog - te)[0] * fz)  # y moment about the trailing edge
    s_cp = m_te / normal
    s, gap, p, count = near_wall_profile(run, g, t_from)
    dp, U = g["dp"], g["speed"]
    q = 0.5 * RHO0 * U**2
    th = g["theory"]
    if U > 0:
        # the spray root: the pressure peak, then upstream to where the pressure falls to half of it
        k = j = int(np.argmax(p))
        while j + 1 < len(p) and p[j + 1] >= 0.5 * p[k]:
            j += 1
        l_sph = s[j] + 0.25 * dp
        n_th = q * WETTED * tau * th["c_n_over_tau"]
        c_n_at_l = normal / (q * l_sph * tau * reference(l_sph, U)["c_n_over_tau"])
    else:  # still water: wetted up to the level, the reference is the stand-off alone
        l_sph, n_th, c_n_at_l = g["draft"] / math.sin(tau), float("nan"), float("nan")
    wet = (s > 0.2 * l_sph) & (s < 0.7 * l_sph)
    summary = json.load(open(os.path.join(run, "summary.json")))
    return {"trim_deg": g["trim_deg"], "per_draft": g["per_draft"], "froude": g["froude"], "dp_m": dp,
            "excluded": summary.get("excluded_particles", 0), "boundary": g["boundary"], "slip": g["slip"],
            "variant": g.get("variant", ""),
            "speed_mps": U, "normal_force_N": normal, "normal_force_theory_N": n_th, "force_ratio": normal / n_th,
            "force_unsteadiness": blocks.std() / normal, "force_mean_error": error, "cp_m": s_cp,
            "cp_theory_m": th["cp_from_trailing_edge"] * WETTED, "wetted_length_m": l_sph,
            "wetted_length_theory_m": WETTED, "c_n_ratio_at_wetted_length": c_n_at_l,
            "standoff_dp": (gap[wet].mean() - 0.5 * dp) / dp, "lift_N": fz, "drag_N": fx,
            "drag_over_lift": fx / fz, "snapshots": count, "wall_time_s": summary.get("wall_time_s", 0)}


def finished(run):
    path = os.path.join(run, "summary.json")
    ok = os.path.exists(path) and json.load(open(path)).get("status") == "finished"
    if not ok:
        print(f"{run}: not finished, left out", file=sys.stderr)
    return ok


def cmd_analyse(a):
    rows = [analyse(r) for r in a.runs if finished(r)]
    wr = csv.DictWriter(sys.stdout, fieldnames=list(rows[0]))
    wr.writeheader()
    for r in rows:
        wr.writerow({k: (f"{v:.5g}" if isinstance(v, float) else v) for k, v in r.items()})


def cmd_table(a):
    """The markdown table of docs/validation.md "The 2-D planing plate" from results.csv."""
    rows = list(csv.DictReader(open(a.results)))
    rows.sort(key=lambda r: (float(r["speed_mps"]) == 0, float(r["froude"]), float(r["per_draft"]), model(r)))
    print("| trim | particles in the draft (dp mm) | U / sqrt(g l) (U m/s) | boundary | N / theory (+- the mean's standard error) | unsteadiness | centre of pressure / theory | wetted length / l | C_N on its wetted length / theory | stand-off (dp) | dropped particles | wall time |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    def v(r, k):
        return float(r[k])
    for r in rows:
        still = v(r, "speed_mps") == 0
        dash = "-"
        cells = [f"{v(r,'trim_deg'):g}", "%g (%.2f)" % (v(r,'per_draft'), 1000*v(r,'dp_m')),
                 "still water" if still else "%g (%.2f)" % (v(r,'froude'), v(r,'speed_mps')), MODELS[model(r)][0],
                 dash if still else "%.2f +- %.2f" % (v(r,'force_ratio'), v(r,'force_ratio') * v(r,'force_mean_error')), dash if still else "%.0f %%" % (100*v(r,'force_unsteadiness')),
                 dash if still else "%.2f" % (v(r,'cp_m')/v(r,'cp_theory_m')),
                 dash if still else "%.2f" % (v(r,'wetted_length_m')/v(r,'wetted_length_theory_m')),
                 dash if still else "%.2f" % v(r,'c_n_ratio_at_wetted_length'), "%.2f" % v(r,'standoff_dp'), r['excluded'],
                 "%.0f s" % v(r,'wall_time_s')]
        print("| " + " | ".join(cells) + " |")


MODELS = {("dbc", "", ""): ("DBC", "tab:red", "o"), ("mdbc", "free_slip", ""): ("mDBC free slip", "tab:blue", "s"),
          ("mdbc", "no_slip", ""): ("mDBC no slip", "tab:green", "^"),
          ("mdbc", "no_slip", "tow-drywall"): ("mDBC no slip, gradient clone, no tension, dry particles at the wall's velocity",
                                               "tab:purple", "D"),
          ("mdbc", "free_slip", "tow-drywall"): ("mDBC free slip, gradient clone, no tension, dry particles at the wall's "
                                                 "velocity", "tab:olive", "P"),
          ("mdbc", "free_slip", "tow"): ("mDBC free slip, gradient clone, no tension, dry particles with the water: the tow's",
                                         "tab:cyan", "v")}


def model(r):
    """A results row's key in MODELS."""
    return (r["boundary"], r["slip"], r.get("variant", "") or "")


def cmd_plot(a):
    import matplotlib.pyplot as plt
    rows = list(csv.DictReader(open(a.results)))
    num = lambda r, k: float(r[k]) if r[k] not in ("", "nan") else float("nan")  # noqa: E731
    fig, grid = plt.subplots(2, 2, figsize=(11, 8))
    axes = grid.ravel()
    base = [r for r in rows if abs(num(r, "froude") - 1.0) < 1e-6 and num(r, "speed_mps") > 0]
    panels = [("force_ratio", None, "normal force / linear theory at the plate's placement"),
              ("c_n_ratio_at_wetted_length", None, "C_N on the wetted length it has / theory there"),
              ("cp_m", "cp_theory_m", "centre of pressure / linear theory")]
    for key, (label, colour, marker) in MODELS.items():
        for trim, fill in ((10.0, colour), (4.0, "none")):
            sel = sorted((r for r in base if model(r) == key and num(r, "trim_deg") == trim),
                         key=lambda r: num(r, "per_draft"))
            if not sel:
                continue
            n = [num(r, "per_draft") for r in sel]
            kw = dict(color=colour, marker=marker, mfc=fill, label=f"{label}, {trim:g} deg")
            for ax, (key, over, _) in zip(axes, panels):
                ax.plot(n, [num(r, key) / (num(r, over) if over else 1) for r in sel], **kw)
    for ax, (_, _, what) in zip(axes, panels):
        ax.axhline(1, color="k", lw=0.8)
        ax.set_xlabel("particles in the trailing edge's draft d / dp")
        ax.set_ylabel(what)
        ax.set_ylim(0, 2.5)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    axes[0].set_title("held at the placement the theory gives l = 0.1 m, U / sqrt(g l) = 1", fontsize=9)
    sweep = [r for r in rows if num(r, "trim_deg") == 10.0 and num(r, "per_draft") == a.sweep_per_draft]
    for key, (label, colour, marker) in MODELS.items():
        sel = sorted((r for r in sweep if model(r) == key), key=lambda r: num(r, "speed_mps"))
        if len(sel) > 1:
            axes[3].plot([num(r, "speed_mps") for r in sel], [num(r, "standoff_dp") for r in sel],
                         color=colour, marker=marker, label=label)
    axes[3].set_xlabel("stream speed U (m/s); 0: still water, the same plate and tank")
    axes[3].set_ylabel("fluid stand-off from the bottom (dp)")
    axes[3].set_title(f"10 deg, {a.sweep_per_draft:g} particles in the draft", fontsize=9)
    axes[3].grid(alpha=0.3)
    axes[3].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(a.img, "planing-plate.png"), dpi=110)
    if a.profiles:
        pressure_profiles(a.profiles, os.path.join(a.img, a.profiles_file))


def pressure_profiles(runs, path):
    """The first fluid layer's pressure along the bottom against the linear solution's."""
    import matplotlib.pyplot as plt
    from planing_theory import PlaningPlate
    fig, ax = plt.subplots(figsize=(7, 4.2))
    g0 = json.load(open(os.path.join(runs[0], "plate.json")))
    tau, U = math.radians(g0["trim_deg"]), g0["speed"]
    theory = PlaningPlate(U / math.sqrt(G * WETTED))
    x = np.linspace(0.01, 0.995, 200)  # from the spray root
    ax.plot((1 - x) * WETTED / WETTED, RHO0 * U**2 * tau * theory.pressure(x) / (0.5 * RHO0 * U**2), "k-",
            label="linear theory, l = 0.1 m")
    for run in runs:
        g = json.load(open(os.path.join(run, "plate.json")))
        label, colour, _ = MODELS[model(g)]
        s, gap, p, _ = near_wall_profile(run, g, (1 - WINDOW) * g["end_time"])
        ax.plot(s / WETTED, p / (0.5 * RHO0 * g["speed"] ** 2), color=colour, ls={2: ":", 3: "--"}.get(g["per_draft"], "-"),
                label=f"{label}, {g['per_draft']:g} particles in the draft")
    ax.set_xlabel("distance ahead of the trailing edge / l")
    ax.set_ylabel("p / (rho U^2 / 2)")
    ax.set_ylim(-0.2, 1.5)
    ax.set_title(f"{g0['trim_deg']:g} deg, U / sqrt(g l) = {g0['froude']:g}: mean over 16-32 l / U")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("case")
    c.add_argument("out")
    c.add_argument("--trim-deg", type=float, required=True)
    c.add_argument("--per-draft", type=float, required=True)
    c.add_argument("--boundary", default="dbc", choices=["dbc", "mdbc"])
    c.add_argument("--slip", default="free_slip", choices=["free_slip", "no_slip", "own"])
    c.add_argument("--froude", type=float, default=1.0, help="U / sqrt(g l) (default 1)")
    c.add_argument("--reference-speed", type=float, default=0.0)
    c.add_argument("--still", action="store_true", help="the --froude case's plate and tank in still water")
    c.add_argument("--dry-velocity", choices=["fluid", "wall"],
                   help="with mdbc: physics.mdbc_dry_velocity (the solver's default: fluid; before 2026-12-24 wall)")
    c.add_argument("--tow-defaults", action="store_true",
                   help="with mdbc: the tow's settings, the gradient clone and no tension at the boundaries")
    c.set_defaults(func=cmd_case)
    an = sub.add_parser("analyse")
    an.add_argument("runs", nargs="+")
    an.set_defaults(func=cmd_analyse)
    tb = sub.add_parser("table")
    tb.add_argument("results")
    tb.set_defaults(func=cmd_table)
    pl = sub.add_parser("plot")
    pl.add_argument("results")
    pl.add_argument("img")
    pl.add_argument("--sweep-per-draft", type=float, default=2.0)
    pl.add_argument("--profiles", nargs="*", default=[], help="runs whose pressure along the bottom to draw")
    pl.add_argument("--profiles-file", default="planing-plate-pressure.png", help="the file (in IMG) they are drawn to")
    pl.set_defaults(func=cmd_plot)
    a = ap.parse_args()
    a.func(a)


if __name__ == "__main__":
    main()
