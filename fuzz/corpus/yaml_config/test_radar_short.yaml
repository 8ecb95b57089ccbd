# A 4-second flight toward two boxes for the radar tests: accelerate to 3 m/s along x.
name: radar_short
seed: 5
duration_s: 4
scene: {file: two_boxes.xml, extent_m: 20}
trajectory:
  waypoints: [[-6, 0, 1.5], [2, 0, 1.5]]
  speed_mps: 3
  hold_s: 0.3
  yaw: fixed
sensors:
  radar:
    p_BR_B: [0.1, 0.0, -0.03]
    rpy_BR_deg: [0, 5, 0]
    max_points: 64
