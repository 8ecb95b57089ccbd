# expect: wrong_type.yaml:3:13: 'duration_s' expected a number, got 'long'
name: wrong_type
duration_s: long
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1]]}
