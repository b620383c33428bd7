# A floating box in 2-D: 0.4 m wide, 0.2 m high, density 500 kg/m3 (40 kg per metre of
# span, from density x geometric area), x from 0.8 to 1.2 m, in a tank with walls at x = 0 and
# 2.0 m and its floor at z = 0. The water surface is at z = 0.6 before the box is placed; the box's
# bottom at z = 0.55 and the water inside its outline removed; released at rest, free in heave,
# sway and pitch. Equilibrium draft M / (rho B) = 0.1 m; with the displaced water the free surface
# rises to about 0.61 m and the CoG settles there (docs/validation.md).
name: floating-box-2d
dimensions: 2
dp: 0.01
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
  - wall: {min: [0, 0], max: [2.0, 1.0], faces: [left, right, bottom], layers: 3}
  - fluid: {min: [0, 0], max: [2.0, 0.6]}
bodies:
  - name: box
    box: {min: [0.8, 0.55], max: [1.2, 0.75]}
    density: 500
floating: {output_interval: 0.002}
gauges:
  - {name: level_left, type: level, position: [0.4], interval: 0.002}
  - {name: level_right, type: level, position: [1.6], interval: 0.002}
