# Still water in a 2-D tank with two nested refined boxes across its free surface
# (tests/test_refinement.cpp): still-water-2d.yaml and a second box 0.42 <= x <= 0.58,
# 0.3 <= z <= 0.6 at dp 0.005 inside the first: three levels, each on its own time step.
name: still-water-3-levels-2d
dimensions: 2
dp: 0.02
end_time: 0.2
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
  - {min: [0.42, 0.3], max: [0.58, 0.6]}
