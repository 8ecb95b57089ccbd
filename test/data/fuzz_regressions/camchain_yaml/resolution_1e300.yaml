cam0:
  camera_model: pinhole
  intrinsics: [8, 8, 8, 6]
  resolution: [1e300, 12]
  T_cam_imu:
  - [1, 0, 0, 0]
  - [0, 1, 0, 0]
  - [0, 0, 1, 0]
  - [0, 0, 0, 1]
