# The towing rig in 2-D (seed sections 2.2 and 2.5): a box hull 1.0 m long and 0.2 m
# high, 60 kg per metre of span (static draft 0.06 m) with its CoG 5 cm aft of the middle, hung
# from a vertical slider (heave free) with a hinge at the towing point (pitch free) 0.2 m ahead of
# and 0.05 m above its CoG, in still water 0.6 m deep. Released level, 2 cm above its static
# waterline, it heaves and trims by the stern; joints/rig.csv
# reports the rig's reaction on the hull at the towing point (fx_N: the horizontal reaction; in a
# current or a tow it balances the drag, fx = -drag, docs/case-format.md).
name: towing-rig-2d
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
  - wall: {min: [0, 0], max: [4.0, 1.0], faces: [left, right, bottom], layers: 3}
  - fluid: {min: [0, 0], max: [4.0, 0.6]}
bodies:
  - name: hull
    box: {min: [1.5, 0.56], max: [2.5, 0.76]}
    mass: 60
    cog: [1.95, 0.66]
joints:
  - name: rig
    type: slider_hinge
    body: hull
    point: [2.15, 0.71]
floating: {output_interval: 0.002}
gauges:
  - {name: level_bow, type: level, position: [3.0], interval: 0.005}
