# Still water in a 3-D tank with a refined box across its free surface (tests/test_refinement.cpp):
# water 0.6 x 0.36 m filling 0 <= z <= 0.3 m at dp 0.03 (H/10), the box 0.18 <= x <= 0.42,
# 0.09 <= y <= 0.27, 0.09 <= z <= 0.42 at dp 0.015. Reference: p = rho0 g (H - z) on both levels.
name: still-water-refined-3d
dimensions: 3
dp: 0.03
end_time: 1.0
output_interval: 0
physics:
  h_over_dp: 1.5
  alpha: 0.01
  density_diffusion: fourtakas
  delta: 0.1
  coefsound: 20
  cfl: 0.2
  hydrostatic_walls: true
geometry:
  - fluid: {min: [0, 0, 0], max: [0.6, 0.36, 0.3]}
  - wall: {min: [0, 0, 0], max: [0.6, 0.36, 0.6], faces: [left, right, front, back, bottom], layers: 3}
refinement:
  - {min: [0.18, 0.09, 0.09], max: [0.42, 0.27, 0.42]}
