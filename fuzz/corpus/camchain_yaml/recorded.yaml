# Kalibr camchain: pinhole camera, no distortion. T_cam_imu maps body (IMU) points into the
# camera frame (x right, y down, z forward): p_C = T_cam_imu p_B.
cam0:
  camera_model: pinhole
  intrinsics: [8.25, 8.5, 7.5, 5.5]
  distortion_model: radtan
  distortion_coeffs: [0, 0, 0, 0]
  resolution: [16, 12]
  T_cam_imu:
  - [0, -1, 0, 0.02]
  - [0, 0, -1, -0.029999999999999999]
  - [1, 0, 0, -0.10000000000000001]
  - [0, 0, 0, 1]
  timeshift_cam_imu: 0.0
  rostopic: /cam0/image_raw
