# expect: 'name' must be a folder name of letters, digits, '_', '-' or '.' (not first; no path), got '..'
name: ..
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1]]}
