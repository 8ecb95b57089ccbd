# The default flight: a minute of figure-eights over the flat test ground, VN100-class IMU.
name: default
seed: 1
duration_s: 60
physics_rate_hz: 1000
groundtruth_rate_hz: 200
scene:
  type: flat
  seed: 0
  params: {size_m: 100}
trajectory:
  type: figure_eight
  center: [0, 0, 2]
  size_m: [24, 12]
  height_variation_m: 1.0
  laps: 3
  speed_mps: 5.0
  hold_s: 2.0
  yaw: velocity
sensors:
  imu:
    rate_hz: 200
    accelerometer_noise_density: 1.4e-3   # m/s²/√Hz
    accelerometer_random_walk: 8.5e-5     # m/s³/√Hz
    gyroscope_noise_density: 5.5e-5       # rad/s/√Hz
    gyroscope_random_walk: 1.7e-6         # rad/s²/√Hz
