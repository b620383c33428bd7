# SPHERIC benchmark 2: dam break with a box obstacle (Kleefsman et al. 2005).
# Tank 3.22 x 1.0 x 1.0 m; water x = 1.992 .. 3.22 m over the full width, 0.55 m deep; box
# 0.161 (x) x 0.403 (y) x 0.161 (z) m on the floor at x = 0.664 .. 0.825, y = 0.2955 .. 0.6985.
# Pressure gauges on the box sample the fluid one dp off the face (offset), along its normal.
name: dambreak-3d
dimensions: 3
dp: 0.02
end_time: 1.6
output_interval: 0.05
physics:
  kernel: wendland
  coefh: 1.0
  alpha: 0.1
  density_diffusion: fourtakas
  delta: 0.1
  coefsound: 20
  cfl: 0.2
geometry:
  - wall: {min: [0, 0, 0], max: [3.22, 1.0, 1.0], faces: [left, right, front, back, bottom], layers: 2}
  - obstacle: {min: [0.6635, 0.2955, 0], max: [0.8245, 0.6985, 0.161], faces: [left, right, front, back, top], layers: 2}
  - fluid: {min: [1.992, 0, 0], max: [3.22, 1.0, 0.55]}
gauges:
  - {name: h_x0496, type: level, position: [0.496, 0.5], interval: 0.001}
  - {name: h_x0992, type: level, position: [0.992, 0.5], interval: 0.001}
  - {name: h_x1488, type: level, position: [1.488, 0.5], interval: 0.001}
  - {name: h_x2638, type: level, position: [2.638, 0.5], interval: 0.001}
  - {name: P1, type: pressure, point: [0.8245, 0.4715, 0.021], normal: [1, 0, 0], interval: 0.001}
  - {name: P2, type: pressure, point: [0.8245, 0.4715, 0.061], normal: [1, 0, 0], interval: 0.001}
  - {name: P3, type: pressure, point: [0.8245, 0.4715, 0.101], normal: [1, 0, 0], interval: 0.001}
  - {name: P4, type: pressure, point: [0.8245, 0.4715, 0.141], normal: [1, 0, 0], interval: 0.001}
  - {name: P5, type: pressure, point: [0.8035, 0.4715, 0.161], normal: [0, 0, 1], interval: 0.001}
  - {name: P6, type: pressure, point: [0.7635, 0.4715, 0.161], normal: [0, 0, 1], interval: 0.001}
  - {name: P7, type: pressure, point: [0.7235, 0.4715, 0.161], normal: [0, 0, 1], interval: 0.001}
  - {name: P8, type: pressure, point: [0.6835, 0.4715, 0.161], normal: [0, 0, 1], interval: 0.001}
