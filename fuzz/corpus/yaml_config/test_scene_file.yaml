# A scene from an MJCF file beside this one.
name: scene_file
duration_s: 1
scene: {file: two_boxes.xml, extent_m: 20}
trajectory:
  waypoints: [[0, 0, 1.5]]
