# expect: 'faults.camera_freeze' is not a known key; allowed here: camera_blackout, drop, duplicate, radar_outage, seed, time_offset_s
name: unknown_fault
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1]]}
faults:
  camera_freeze: {start_s: 1, end_s: 2}
