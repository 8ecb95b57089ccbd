# expect: 'trajectory.waypoints[1]' must have finite coordinates within ±10000 m (10 km)
# expect: 'trajectory.waypoints[2]' must have finite coordinates within ±10000 m (10 km)
name: far_waypoint
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1], [1e300, 0, 1], [0, 0, 1000001], [5, 0, 1]]}
