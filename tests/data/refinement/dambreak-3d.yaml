# A 3-D dam break in a narrow tank (the 2-D dambreak-2d.yaml of this folder made 3-D): a water
# column 0.2 x 0.1 x 0.2 m collapsing along a tank 0.8 m long and 0.1 m wide at dp 0.02, the column
# and the first half metre of the tank in a refined box 0 <= x <= 0.5, 0 <= z <= 0.26 at dp 0.01,
# across the tank's width, that holds the walls under, behind and beside it: the surge runs out of
# the box onto the coarse level at about 0.16 s (tests/test_refinement.cpp). Reference: the uniform
# run at dp 0.01 (refinement removed, dp halved).
name: dambreak-refined-3d
dimensions: 3
dp: 0.02
end_time: 0.25
output_interval: 0
physics:
  h_over_dp: 1.5
  alpha: 0.02
  density_diffusion: fourtakas
  delta: 0.1
  coefsound: 20
  cfl: 0.2
geometry:
  - wall: {min: [0, 0, 0], max: [0.8, 0.1, 0.4], faces: [left, right, front, back, bottom], layers: 3}
  - fluid: {min: [0, 0, 0], max: [0.2, 0.1, 0.2]}
refinement:
  - {min: [0.0, 0.0, 0.0], max: [0.5, 0.1, 0.26]}
gauges:
  - {name: front, type: front, interval: 0.005}
