# The wedge drop of wedge-drop-2d.yaml with a smaller fine box that follows the wedge down
# (tests/test_refinement.cpp): dp 0.02 m in the tank, 0.01 m in the box 0.52 <= x <= 1.96,
# 0.98 <= z <= 1.7 at the start (the wedge's keel at z = 1.1, its chines 0.12 m inside the
# sides), moved with the wedge's CoG along z at every coarse step. The reference is the uniform
# run at dp 0.01, as for the fixed box.
name: wedge-drop-following-2d
dimensions: 2
dp: 0.02
end_time: 0.03
output_interval: 0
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
  - {min: [0.52, 0.98], max: [1.96, 1.7], follow: wedge, follow_axes: [z]}
