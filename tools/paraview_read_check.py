"""Reads a run's snapshots the way ParaView does (optional check; needs Debian's python3-paraview).

Usage: pvbatch tools/paraview_read_check.py RUN_DIR
Prints the series' times and, for the last snapshot (one .vtp, or a partitioned run's .pvtp and its
pieces), the number of points and the point arrays; exits 1 if ParaView finds no points.
"""
import sys

from paraview.simple import PVDReader  # noqa: E402 (pvbatch's own module)

run = sys.argv[1]
reader = PVDReader(FileName=f"{run}/snapshots/particles.pvd")
times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
reader.UpdatePipeline(times[-1])
points = reader.GetDataInformation().GetNumberOfPoints()
print(f"{run}: {len(times)} snapshots, last at t = {times[-1]:.6g} s: {points} points, arrays {sorted(reader.PointData.keys())}")
sys.exit(0 if points > 0 else 1)
