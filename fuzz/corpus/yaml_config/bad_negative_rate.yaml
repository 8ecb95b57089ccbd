# expect: 'sensors.imu.rate_hz' must be a number in [1, 10000], got -200
name: negative_rate
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1]]}
sensors:
  imu: {rate_hz: -200}
