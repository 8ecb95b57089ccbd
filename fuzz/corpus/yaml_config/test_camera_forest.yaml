# A short daylight flight along the free lane of a forest, for the camera (preview, saved images).
name: camera_forest
seed: 5
duration_s: 8
scene:
  type: forest
  seed: 1
  params: {size_m: 60, trees: 200, clutter: 150, lane_a_m: 16, lane_b_m: 10, lane_width_m: 4}
trajectory:
  type: waypoints
  waypoints: [[16, 0, 1.5], [11.3, 7.1, 1.6], [0, 10, 1.5], [-11.3, 7.1, 1.4], [-16, 0, 1.5]]
  speed_mps: 4
  hold_s: 0.5
  yaw: velocity
sensors:
  camera:
    width: 360
    height: 270
