# expect: 'sensors.imu.rate_hz' must divide physics_rate_hz (1000) evenly
name: imu_rate_not_dividing
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1]]}
sensors:
  imu: {rate_hz: 300}
