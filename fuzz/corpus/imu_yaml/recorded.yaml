# Kalibr IMU noise model (continuous time); the IMU frame is the body frame B.
imu0:
  T_i_b:
  - [1, 0, 0, 0]
  - [0, 1, 0, 0]
  - [0, 0, 1, 0]
  - [0, 0, 0, 1]
  accelerometer_noise_density: 0.0014
  accelerometer_random_walk: 8.5000000000000006e-05
  gyroscope_noise_density: 0.000125
  gyroscope_random_walk: 1.7e-06
  update_rate: 200
  rostopic: /imu0
