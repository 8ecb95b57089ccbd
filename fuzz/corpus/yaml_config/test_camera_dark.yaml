# Indoors with every light off: only the onboard spotlight; long exposure and high gain.
name: camera_dark
seed: 5
duration_s: 8
scene: {type: indoor, seed: 1}
trajectory:
  type: waypoints
  waypoints: [[3.5, 3, 1.4], [24.5, 3, 1.4]]
  speed_mps: 3
  hold_s: 0.5
  yaw: velocity
sensors:
  camera:
    width: 360
    height: 270
    exposure: {exposure_ms: 20, gain_db: 12}
    lighting:
      ambient: 0
      headlight: 0
      sky: 0
      scene_lights: false
      onboard_light: {enabled: true, cutoff_deg: 30}
