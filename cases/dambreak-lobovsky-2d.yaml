# 2-D dam break of Lobovsky et al. (2014): column 0.6 m long and 0.3 m high against the left
# wall of a tank 1.61 m long. Compared with the ETSIN front in shared/data/dambreak-front.
# dp = H/30 here; the tests also run H/60 (--dp 0.005).
name: dambreak-lobovsky-2d
dimensions: 2
dp: 0.01
end_time: 0.45
output_interval: 0.05
physics:
  kernel: wendland
  coefh: 1.0
  alpha: 0.02
  density_diffusion: fourtakas
  delta: 0.1
  coefsound: 20
  cfl: 0.2
geometry:
  - wall: {min: [0, 0], max: [1.61, 0.6], faces: [left, right, bottom], layers: 3}
  - fluid: {min: [0, 0], max: [0.6, 0.3]}
gauges:
  - {name: front, type: front, interval: 0.002}
