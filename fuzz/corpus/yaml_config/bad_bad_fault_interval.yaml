# expect: 'faults.camera_blackout.end_s' must be after start_s
name: bad_fault_interval
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1]]}
faults:
  camera_blackout: {start_s: 5, end_s: 2}
