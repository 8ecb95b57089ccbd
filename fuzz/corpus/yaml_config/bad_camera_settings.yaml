# expect: 'sensors.camera.fog.visibility_m' must be a number >= 0, got -5
# expect: 'sensors.camera.width' must be an integer in [1, 4096], got 0
# expect: 'sensors.camera.fov_deg' must be a number in (0, 180), got 180
# expect: 'sensors.camera.rate_hz' must divide physics_rate_hz (1000) evenly
name: camera_settings
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1]]}
sensors:
  camera:
    width: 0
    fov_deg: 180
    rate_hz: 30
    fog: {visibility_m: -5}
