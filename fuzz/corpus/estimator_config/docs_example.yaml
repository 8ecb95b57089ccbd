max_features: 30
radar:
  doppler: {noise_variance: 0.01}
radvio:
  vision: {fast_threshold: 8}
rrxio:
  radar: {velocity_chi2_gate: 11.3}
