# Still water in a 2-D tank with a refined box across its free surface (tests/test_refinement.cpp):
# water 1.0 m long filling 0 <= z <= 0.5 m at dp 0.02 (H/25), the box 0.35 <= x <= 0.65,
# 0.15 <= z <= 0.7 at dp 0.01. Reference: p = rho0 g (H - z) on both levels and no flow.
name: still-water-refined-2d
dimensions: 2
dp: 0.02
end_time: 2.0
output_interval: 0
physics:
  h_over_dp: 2.0
  alpha: 0.01
  density_diffusion: fourtakas
  delta: 0.1
  coefsound: 20
  cfl: 0.2
  hydrostatic_walls: true
geometry:
  - fluid: {min: [0, 0], max: [1.0, 0.5]}
  - wall: {min: [0, 0], max: [1.0, 0.9], faces: [left, right, bottom], layers: 4}
refinement:
  - {min: [0.35, 0.15], max: [0.65, 0.7]}
