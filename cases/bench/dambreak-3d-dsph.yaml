# Benchmark twin of DualSPHysics' 3-D dam break: dp = 0.01 m, tank 1.6 x 0.67 x 0.4 m
# (walls bottom and four sides), water 0.4 x 0.67 x 0.3 m in the corner at the origin, a hollow
# square column 0.12 x 0.12 x 0.45 m at x = 0.9, y = 0.24 (walls on its sides and top),
# h = 1.0 sqrt(3) dp, Wendland, alpha 0.1, Fourtakas delta 0.1, coefsound 20, CFL 0.2, Symplectic.
# Measured with: froude run cases/bench/dambreak-3d-dsph.yaml --threads 2 --end-time 0.02
name: dambreak-3d-dsph
dimensions: 3
dp: 0.01
end_time: 0.02
output_interval: 0
lattice: nodes
physics:
  kernel: wendland
  coefh: 1.0
  alpha: 0.1
  density_diffusion: fourtakas
  delta: 0.1
  coefsound: 20
  cfl: 0.2
  integrator: symplectic
geometry:
  - wall: {min: [0, 0, 0], max: [1.6, 0.67, 0.4], faces: [left, right, front, back, bottom], layers: 1}
  - obstacle: {min: [0.9, 0.24, 0], max: [1.02, 0.36, 0.45], faces: [left, right, front, back, top], layers: 1}
  - fluid: {min: [0, 0, 0], max: [0.4, 0.67, 0.3]}
