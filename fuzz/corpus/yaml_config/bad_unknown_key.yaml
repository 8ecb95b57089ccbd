# expect: unknown_key.yaml:3:1: 'speeed' is not a known key; allowed here:
name: unknown_key
speeed: 3
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1]]}
