# expect: 'trajectory.waypoints[1]' repeats the previous waypoint
name: repeated_waypoint
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1], [0, 0, 1]]}
