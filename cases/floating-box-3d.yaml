# The floating box of floating-box-2d.yaml in 3-D: 0.4 x 0.4 x 0.2 m, density 500 kg/m3
# (16 kg), x 0.8-1.2, y 0.3-0.7, bottom at z = 0.55, in a tank 2.0 x 1.0 m with water 0.6 m deep
# (the water inside the box's outline removed), released at rest and free in all six degrees of
# freedom. Equilibrium draft 0.1 m. dp = 0.02 m (about 150,000 fluid particles); the box's faces
# fall on cell faces for dp = 0.05, 0.025, 0.02, 0.01.
name: floating-box-3d
dimensions: 3
dp: 0.02
end_time: 3.0
output_interval: 0.05
physics:
  kernel: wendland
  coefh: 1.0
  alpha: 0.05
  density_diffusion: fourtakas
  delta: 0.1
  coefsound: 20
  cfl: 0.2
  hydrostatic_walls: true
geometry:
  - wall: {min: [0, 0, 0], max: [2.0, 1.0, 1.0], faces: [left, right, front, back, bottom], layers: 3}
  - fluid: {min: [0, 0, 0], max: [2.0, 1.0, 0.6]}
bodies:
  - name: box
    box: {min: [0.8, 0.3, 0.55], max: [1.2, 0.7, 0.75]}
    density: 500
floating: {output_interval: 0.002}
gauges:
  - {name: level_left, type: level, position: [0.4, 0.5], interval: 0.002}
  - {name: level_right, type: level, position: [1.6, 0.5], interval: 0.002}
