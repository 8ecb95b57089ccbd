# expect: 'sensors.imu.rate_hz' must divide physics_rate_hz (500) evenly
name: default_imu_rate_not_dividing
physics_rate_hz: 500
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1]]}
