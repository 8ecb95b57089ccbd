max_features: 25
estimate_camera_extrinsics: true
imu_only_step_s: 0.005
max_measurement_latency_s: 0.1
camera:
  width: 640
  height: 480
  fx: 400
  fy: 400
  cx: 320
  cy: 240
  q_BC_xyzw: [0.5, -0.5, 0.5, -0.5]
  p_BC_B: [0.1, 0, 0]
process_noise: {preset: vn100, yaw: 0.01}
vision:
  enabled: true
  pyramid_levels: 4
  fast_threshold: 10
  num_buckets: 8
  border_px: 8
  use_huber: true
health: {max_speed_mps: 50, max_position_m: 10000, max_covariance: 1e6}
radar:
  doppler: {noise_variance: 0.02}
rio:
  max_features: 0
vio:
  vision: {fast_threshold: 12}
