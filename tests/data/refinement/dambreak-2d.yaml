# A 2-D dam break (cases/dambreak-2d.yaml's settings, smaller): a water column 0.4 x 0.4 m
# collapsing along a 1.6 m tank at dp 0.02, the column and the first metre of the tank in a refined
# box 0 <= x <= 1.0, 0 <= z <= 0.5 at dp 0.01 that holds the walls under and behind it: the surge
# runs out of the box onto the coarse level at about 0.25 s (tests/test_refinement.cpp).
# Reference: the uniform run at dp 0.01 (refinement removed, dp halved).
name: dambreak-refined-2d
dimensions: 2
dp: 0.02
end_time: 0.35
output_interval: 0
physics:
  kernel: wendland
  coefh: 1.0
  alpha: 0.02
  density_diffusion: fourtakas
  delta: 0.1
  coefsound: 20
  cfl: 0.2
geometry:
  - wall: {min: [0, 0], max: [1.6, 0.8], faces: [left, right, bottom], layers: 4}
  - fluid: {min: [0, 0], max: [0.4, 0.4]}
refinement:
  - {min: [0.0, 0.0], max: [1.0, 0.5]}
gauges:
  - {name: front, type: front, interval: 0.005}
