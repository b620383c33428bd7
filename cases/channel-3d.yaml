# The channel of channel-2d.yaml in 3-D: a current of 3.0 m/s, 5.2 m long, 0.5 m deep and 1.0 m
# wide with periodic side walls (y), inlet at x = 0 and outlet at x = 5.2 m, floor moving with the
# current. dp = 0.05 m (22,800 fluid particles); the domain and floor reach far enough behind the
# inlet and outlet for the buffers of any dp up to 1/12 m (the coarsest whose 1 m period still
# holds three neighbour cells), e.g. --dp 0.0833333333333333 for a quick 20 s run.
name: channel-3d
dimensions: 3
dp: 0.05
end_time: 20.0
output_interval: 0.5
domain: {min: [-0.7, 0, -0.3], max: [5.9, 1.0, 1.0]}
periodic: [y]
physics:
  kernel: wendland
  coefh: 1.0
  alpha: 0.01
  coefsound: 20
  reference_speed: 3.0
checkpoints: {every: 2.0}
geometry:
  - wall: {min: [-0.7, 0, 0], max: [5.9, 1.0, 0.8], faces: [bottom], layers: 3, velocity: [3.0, 0, 0]}
  - fluid: {min: [0, 0, 0], max: [5.2, 1.0, 0.5], velocity: [3.0, 0, 0]}
open_boundaries:
  - name: inlet
    point: [0, 0, 0]
    direction: [1, 0, 0]
    velocity: {type: fixed, value: 3.0}
    density: hydrostatic
    level: {type: fixed, z: 0.5}
  - name: outlet
    point: [5.2, 0, 0]
    direction: [-1, 0, 0]
    velocity: extrapolated
    density: extrapolated
    level: extrapolated
gauges:
  - {name: h_x1, type: level, position: [1.0, 0.5], interval: 0.02}
  - {name: h_x26, type: level, position: [2.6, 0.5], interval: 0.02}
  - {name: h_x42, type: level, position: [4.2, 0.5], interval: 0.02}
  - {name: u_x26, type: velocity, point: [2.6, 0.5, 0.25], component: x, interval: 0.02}
