# A short flight for the end-to-end tests of radvio run / record / replay (under 30 s, small camera).
name: pipeline_short
seed: 3
duration_s: 8
physics_rate_hz: 1000
groundtruth_rate_hz: 200
scene:
  type: forest
  seed: 4
  params: {size_m: 40, trees: 60, clutter: 30, lane_a_m: 8, lane_b_m: 5, lane_width_m: 4}
trajectory:
  type: waypoints
  speed_mps: 3.0
  hold_s: 1.5
  yaw: velocity
  waypoints: [[8, 0, 1.5], [5.66, 3.54, 1.6], [0, 5, 1.7], [-5.66, 3.54, 1.6], [-8, 0, 1.5]]
sensors:
  imu: {rate_hz: 200}
  camera: {width: 240, height: 180}
expected:
  imu: {status: ok, ape_max_m: 5}
