# Benchmark twin of DualSPHysics' 2-D dam break: dp = 0.01 m, column 1 x 2 m
# (20,000 fluid particles), tank 4 m long with one layer of DBC wall particles on the bottom,
# left and right walls up to 3 m (1,001 boundary particles), Wendland, h = 1.0 sqrt(2) dp,
# artificial viscosity 0.02, Fourtakas delta 0.1, coefsound 20, CFL 0.2, Symplectic.
# Measured with: froude run cases/bench/dambreak-2d-dsph.yaml --threads 2 --end-time 0.05
name: dambreak-2d-dsph
dimensions: 2
dp: 0.01
end_time: 0.05
output_interval: 0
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
