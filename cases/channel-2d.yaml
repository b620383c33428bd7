# A steady current of 3.0 m/s in a 2-D channel 5.2 m long and 0.5 m deep: inlet at
# x = 0 (imposed velocity, hydrostatic density, level 0.5 m), outlet at x = 5.2 m (velocity,
# density and level extrapolated from the fluid: the flow is supercritical, Froude 1.35). DBC
# floor with its surface at z = 0 (fluid centres from dp/2) moving with the current, as the tank
# floor does in the frame of a towed hull: no boundary layer grows, and the fluid does not slide
# over the wall lattice (a current sliding over a still DBC floor without viscosity goes unstable
# within about a second; with viscosity a boundary layer grows). The fluid starts with the
# current's velocity and hydrostatic pressure, so the channel needs no spin-up.
name: channel-2d
dimensions: 2
dp: 0.02
end_time: 5.0
output_interval: 0.1
domain: {min: [-0.2, -0.1], max: [5.4, 1.0]}
physics:
  kernel: wendland
  coefh: 1.0
  alpha: 0.01
  coefsound: 20
  reference_speed: 3.0
checkpoints: {every: 1.0}
geometry:
  # The floor runs under both buffers.
  - wall: {min: [-0.2, 0], max: [5.4, 0.8], faces: [bottom], layers: 3, velocity: [3.0, 0]}
  - fluid: {min: [0, 0], max: [5.2, 0.5], velocity: [3.0, 0]}
open_boundaries:
  - name: inlet
    point: [0, 0]
    direction: [1, 0]
    velocity: {type: fixed, value: 3.0}
    density: hydrostatic
    level: {type: fixed, z: 0.5}
  - name: outlet
    point: [5.2, 0]
    direction: [-1, 0]
    velocity: extrapolated
    density: extrapolated
    level: extrapolated
gauges:
  - {name: h_x1, type: level, position: [1.0], interval: 0.01}
  - {name: h_x26, type: level, position: [2.6], interval: 0.01}
  - {name: h_x42, type: level, position: [4.2], interval: 0.01}
  - {name: u_x26, type: velocity, point: [2.6, 0.25], component: x, interval: 0.01}
