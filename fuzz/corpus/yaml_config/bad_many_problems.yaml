# expect: 'physics_rate_hz' must be an integer in [500, 100000], got 100
# expect: 'trajectory.speed_mps' must be a number in [0.01, 30], got 0
# expect: 'sensors.imu.gyroscope_noise_density' must be a number >= 0, got -1
# expect: 'sensors.imu.colour' is not a known key
name: many_problems
physics_rate_hz: 100
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1], [1, 0, 1]], speed_mps: 0}
sensors:
  imu: {gyroscope_noise_density: -1, colour: red}
