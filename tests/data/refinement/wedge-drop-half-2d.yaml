# tests/data/refinement/wedge-drop-2d.yaml as its half: the tank mirrored at the wedge's centre
# plane x = 1.24 (key `symmetry`; between lattice planes at both dp, 0.02 and 0.01 m), the refined
# box reaching across it (its face there is open: the levels meet their own images). The wedge is
# given whole (docs/case-format.md).
name: wedge-drop-refined-half-2d
dimensions: 2
dp: 0.02
end_time: 0.03
output_interval: 0
domain: {min: [1.24, -0.2], max: [2.8, 2.0]}
symmetry: [xmin]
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
  - wall: {min: [0, 0], max: [2.48, 1.8], faces: [left, right, bottom], layers: 3}
  - fluid: {min: [0, 0], max: [2.48, 1.1]}
bodies:
  - name: wedge
    mesh: ../../../cases/meshes/wedge-25deg.stl
    transform:
      - rotate: {axis: z, angle_deg: 90}
      - translate: [1.24, -0.2, 1.1]
    mass: 94
    velocity: [0, -5.05]
    dofs: {translate: [z], rotate: []}
floating: {output_interval: 0.001}
refinement:
  - {min: [0.44, 0.6], max: [2.04, 1.75]}
