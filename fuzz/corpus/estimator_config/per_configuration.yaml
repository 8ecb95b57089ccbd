vio:
  vision:
    min_level: 1
    max_level: 2
radvio: {}
rrxio:
  radar: {velocity_chi2_gate: 9.2}
