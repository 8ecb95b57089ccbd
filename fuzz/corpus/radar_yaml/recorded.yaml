# FMCW radar: settings of the simulated sensor and its mounting on the body (IMU) frame B.
# Frame R: x boresight, y left, z up. p_B = R_BR p_R + p_BR_B. radar.csv: t_s = frame
# start; the radial speeds refer to mid-chirp, t_s + chirp_duration_ms / 2000.
name: radar0
extrinsics:
  q_BR_xyzw: [0, 0.149438132473599, 0, 0.988771077936042]
  p_BR_B: [0.05, 0, 0.01]
radar:
  rate_hz: 10
  chirp_duration_ms: 20
  max_range_m: 20.013
  min_range_m: 0.1
  range_resolution_m: 0.078
  v_max_mps: 3.995
  doppler_resolution_mps: 0.133
  az_resolution_deg: 29
  el_resolution_deg: 29
  fov_az_deg: 120
  fov_el_deg: 120
  snr_at_1m_db: 55
  snr_threshold_db: 12
  gain_at_fov_edge_db: -6
  snr_fluctuation_db: 1
  bearing_noise_scale: 1
  false_alarms_per_scan: 0
  ghost_loss_db: 10
  angle_fft_bins: 64
  rays_per_bin: 2
  max_points: 100
  multipath_ghosts: false
  multipath_triangles: false
  peak_grouping: true
  doppler_noise_std_mps: 0.1414213562373095
