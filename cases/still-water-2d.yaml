# Still water in a 2-D tank: water 1.0 m long filling 0 <= z <= 0.5 m, wall particles below
# z = 0 and outside the side walls (x < 0, x > 1), all initialised hydrostatically.
# Reference: p = rho0 g (H - z) at the gauge; particles should stay at rest.
name: still-water-2d
dimensions: 2
dp: 0.01
end_time: 1.5
output_interval: 0.1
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
  - wall: {min: [0, 0], max: [1.0, 0.7], faces: [left, right, bottom], layers: 3}
gauges:
  - {name: p_bottom, type: pressure, point: [0.5, 0.05]}
  - {name: level, type: level, position: [0.5]}
  - {name: vmax, type: max_velocity}
