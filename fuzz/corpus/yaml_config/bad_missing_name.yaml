# expect: 'name' is required
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1]]}
