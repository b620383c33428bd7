# Free-falling wedge entering water: a rigid 2-D wedge of 1.2 m breadth and 25 deg
# deadrise, 94 kg per metre of span, free in vertical motion only, its keel at the still surface
# of water 1.1 m deep in a tank 2.5 m wide at t = 0, moving down at 5.05 m/s (the drop of Yettou et
# al. 2006). The wedge is `froude hull prismatic --length 0.4 --beam 1.2 --deadrise 25
# --bow-length 0 --topside 0.2` (cases/meshes/wedge-25deg.stl), turned so its V lies in the x-z
# plane. bodies/wedge.csv holds its vertical velocity (vz_mps) and the fluid force (fz_N, per
# metre). dp = 0.005 m for the comparison with the experiment (about 110,000 fluid particles);
# docs/validation.md compares dp = 0.01 with Wagner's momentum model.
name: wedge-drop-2d
dimensions: 2
dp: 0.005
end_time: 0.045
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
    velocity: [0, -5.05]
    dofs: {translate: [z], rotate: []}
floating: {output_interval: 0.0002}
