# 2-D dam break: a water column 1 m wide and 2 m high against the left wall of a tank 4 m long
# (walls bottom, left, right, 3 m high), as DualSPHysics' CaseDambreakVal2D: dp = 0.01 m,
# Wendland, coefh 1.0, artificial viscosity 0.02, Fourtakas delta 0.1, coefsound 20, CFL 0.2,
# Symplectic, one layer of DBC wall particles on the lattice nodes (walls on the faces).
name: dambreak-2d
dimensions: 2
dp: 0.01
end_time: 1.0
output_interval: 0.05
lattice: nodes
physics:
  kernel: wendland
  coefh: 1.0
  alpha: 0.02
  density_diffusion: fourtakas
  delta: 0.1
  coefsound: 20
  cfl: 0.2
  integrator: symplectic
geometry:
  - wall: {min: [0, 0], max: [4.0, 3.0], faces: [left, right, bottom], layers: 1}
  - fluid: {min: [0, 0], max: [1.0, 2.0]}
gauges:
  - {name: front, type: front, interval: 0.001}
  - {name: vmax, type: max_velocity, interval: 0.001}
