# The wedge of wedge-drop-2d.yaml forced into the water at a constant 5.05 m/s, for
# Wagner's constant-speed solution: wetted half-width c = pi V t / (2 tan beta), force per metre
# rho pi^3 V^3 t / (4 tan^2 beta), valid until the spray root reaches the chine (c = 0.6 m at
# t = 0.035 s). bodies/wedge.csv: fz_N. docs/validation.md compares dp = 0.01 and 0.005 m.
name: wedge-entry-forced-2d
dimensions: 2
dp: 0.005
end_time: 0.035
output_interval: 0.005
physics:
  kernel: wendland
  coefh: 1.0
  alpha: 0.05
  density_diffusion: fourtakas
  delta: 0.1
  coefsound: 20
  reference_speed: 5.05
  cfl: 0.2
  hydrostatic_walls: true
geometry:
  - wall: {min: [0, 0], max: [2.5, 1.8], faces: [left, right, bottom], layers: 3}
  - fluid: {min: [0, 0], max: [2.5, 1.1]}
bodies:
  - name: wedge
    mesh: meshes/wedge-25deg.stl
    transform:
      - rotate: {axis: z, angle_deg: 90}
      - translate: [1.25, -0.2, 1.1]
    mass: 94
    motion: {velocity: [0, -5.05]}
floating: {output_interval: 0.0002}
