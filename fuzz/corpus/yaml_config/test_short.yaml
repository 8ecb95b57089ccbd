# A 6-second flight for tests: up, across and down over the flat scene.
name: short
seed: 11
duration_s: 6
scene: {type: flat}
trajectory:
  waypoints: [[0, 0, 1.5], [4, 1, 2], [8, 0, 1.5]]
  speed_mps: 4
  hold_s: 0.5
