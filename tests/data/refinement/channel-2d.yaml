# A steady 3 m/s current in a 2-D channel 2.6 m long and 0.48 m deep (cases/channel-2d.yaml,
# shortened; the depth a whole number of the coarse dp, so that the coarse and the fine lattice
# hold the same water) at dp 0.04, with a refined box 1.0 <= x <= 1.8, 0.12 <= z <= 0.72 at dp 0.02 across
# the free surface: the current comes into the box through its upstream face, slides along its
# bottom and leaves through its downstream face (tests/test_refinement.cpp). Reference: the
# uniform run at dp 0.02 (refinement removed, dp halved).
name: channel-refined-2d
dimensions: 2
dp: 0.04
end_time: 1.5
output_interval: 0
domain: {min: [-0.24, -0.16], max: [2.84, 1.0]}
physics:
  kernel: wendland
  coefh: 1.0
  alpha: 0.01
  coefsound: 20
  reference_speed: 3.0
geometry:
  - wall: {min: [-0.24, 0], max: [2.84, 0.8], faces: [bottom], layers: 4, velocity: [3.0, 0]}
  - fluid: {min: [0, 0], max: [2.6, 0.48], velocity: [3.0, 0]}
open_boundaries:
  - name: inlet
    point: [0, 0]
    direction: [1, 0]
    velocity: {type: fixed, value: 3.0}
    density: hydrostatic
    level: {type: fixed, z: 0.48}
  - name: outlet
    point: [2.6, 0]
    direction: [-1, 0]
    velocity: extrapolated
    density: extrapolated
    level: extrapolated
refinement:
  - {min: [1.0, 0.12], max: [1.8, 0.72]}
gauges:
  - {name: h_x06, type: level, position: [0.6], interval: 0.01}
  - {name: h_x14, type: level, position: [1.4], interval: 0.01}
  - {name: h_x22, type: level, position: [2.2], interval: 0.01}
  - {name: u_x14_z02, type: velocity, point: [1.4, 0.2], component: x, interval: 0.01}
  - {name: u_x14_z04, type: velocity, point: [1.4, 0.4], component: x, interval: 0.01}
  - {name: u_x22_z02, type: velocity, point: [2.2, 0.2], component: x, interval: 0.01}
