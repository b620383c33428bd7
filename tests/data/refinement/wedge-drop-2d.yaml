# The free-falling wedge of cases/wedge-drop-2d.yaml (Yettou et al. 2006: 1.2 m breadth, 25 deg
# deadrise, 94 kg per metre, keel at the still surface moving down at 5.05 m/s; here in a tank
# 2.48 m wide, symmetric about x = 1.24 on the lattice, so that its half is wedge-drop-half-2d.yaml)
# with its fine level round it (tests/test_refinement.cpp): dp 0.02 m in the tank, 0.01 m in the box
# 0.44 <= x <= 2.04, 0.6 <= z <= 1.75 that holds the wedge and the water it pushes aside in the
# first 0.03 s. The wedge lives on the fine level; the reference is the uniform run at dp 0.01 (the
# test drops the refinement list).
name: wedge-drop-refined-2d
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
  - {min: [0.44, 0.6], max: [2.04, 1.75]}
