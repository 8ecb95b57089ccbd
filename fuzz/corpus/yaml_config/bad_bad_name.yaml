# expect: 'name' must be a folder name
name: runs/../../etc
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1]]}
