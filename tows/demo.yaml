# The quick-start tow (README): a small prismatic planing hull (0.8 m x 0.2 m, deadrise 20 deg,
# 3 kg) at one speed, Fr = 1.0 on its static waterline (2.7 m/s), at a coarse dp = 0.02 m (beam 10
# particles). The whole chain - mesh hydrostatics, the SPH hydrostatic test, the resistance run,
# averages, Savitsky, report and plots - in 3.8 minutes on 2 cores (measured; `--plan` prints the
# cost). dp = 0.02 m puts only 2.2 particles in the 44 mm draft (the seed asks for 8): the hull
# rides 31 mm high and 1.2 deg under Savitsky's trim; the headline resistance (pressure + ITTC-57 on
# the wetted footprint) is 4.07 N against his 4.64 N, the rig's reaction 2.06 N (docs/validation.md).
name: demo
hull:
  parametric: {family: prismatic, length: 0.8, beam: 0.2, deadrise: 20, bow_length: 0.2, topside: 0.1}
  mass: 3.0                 # kg
  cog: [0.32, 0, 0.06]      # hull frame: x forward from the transom, y to port, z up from the keel
froude_numbers: [1.0]
resolutions: [0.02]
time: {end: 3.0, average_from: 1.0, hydrostatic_end: 2.0, hydrostatic_average_from: 1.0, output_interval: 0.1}
