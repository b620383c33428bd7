# Poiseuille flow between two plates 1 mm apart, started from rest by a body force along x and
# periodic in x (Morris, Fox and Zhu 1997, J. Comput. Phys. 136: nu = 1e-6 m2/s, F = 2e-4 m/s2,
# steady u_max = F L^2 / (8 nu) = 2.5e-5 m/s). 40 particles across the gap; Morris' sound speed
# c^2 >= max(U^2, nu U / L, F L) / 0.01 gives c0 = 10 sqrt(F L) (coefsound 10 with the body force
# as "gravity" and the gap as reference depth); the time step is bounded by 0.125 h^2 / nu.
name: poiseuille-2d
dimensions: 2
dp: 2.5e-5
end_time: 1.0
output_interval: 0.0225   # Morris et al. compare at 0.0225, 0.045, 0.1125 and 0.225 s
domain: {min: [0, -0.0003], max: [0.0005, 0.0013]}
periodic: [x]
physics:
  kernel: wendland
  h_over_dp: 2.0
  viscosity: laminar
  nu: 1.0e-6
  gravity: [2.0e-4, 0]
  coefsound: 10
  reference_depth: 0.001
  density_diffusion: molteni-colagrossi
  hydrostatic_fluid: false
geometry:
  # Plates: 4 layers of wall particles outside z = 0 and z = 1 mm (the kernel support is 4 dp).
  - wall: {min: [0, 0], max: [0.0005, 0.001], faces: [bottom, top], layers: 4}
  - fluid: {min: [0, 0], max: [0.0005, 0.001]}
gauges:
  - {name: u_centre, type: velocity, point: [0.00025, 0.0005], interval: 0.005}
