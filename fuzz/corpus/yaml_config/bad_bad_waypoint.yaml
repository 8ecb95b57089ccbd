# expect: 'trajectory.waypoints[1]' expected a list of 3 numbers [x, y, z]
name: bad_waypoint
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1], [1, 2]]}
