# expect: 'faults.drop.camera' must be a number in [0, 1], got 1.5
name: bad_faults
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1]]}
faults:
  drop: {camera: 1.5}
