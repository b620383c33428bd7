# The quick-start tow (README): a small prismatic planing hull (0.8 m x 0.2 m, deadrise 20 deg,
# 3 kg) at one speed, Fr = 1.0 on its static waterline (2.7 m/s), at a coarse dp = 0.02 m (beam 10
# particles). The whole chain - mesh hydrostatics, the SPH hydrostatic test, the resistance run,
# averages, Savitsky, report and plots - in 4.2 minutes on 2 cores (measured; `--plan` prints the
# cost), with the tow's defaults (mDBC, no tension at the boundaries, the hull's particles along its
# surface). dp = 0.02 m puts only 2.2 particles in the 44 mm draft (the seed asks for 8): the hull
# runs 0.5 deg under Savitsky's trim with its CoG 24 mm above its float; the headline resistance
# (pressure + ITTC-57 on the wetted footprint) is 4.30 N against his 4.64 N (-7 %), the rig's
# reaction (the SPH total, its viscous part the artificial viscosity's) 2.16 N (docs/validation.md).
name: demo
hull:
  parametric: {family: prismatic, length: 0.8, beam: 0.2, deadrise: 20, bow_length: 0.2, topside: 0.1}
  mass: 3.0                 # kg
  cog: [0.32, 0, 0.06]      # hull frame: x forward from the transom, y to port, z up from the keel
froude_numbers: [1.0]
resolutions: [0.02]
time: {end: 3.0, average_from: 1.0, hydrostatic_end: 2.0, hydrostatic_average_from: 1.0, output_interval: 0.1}
