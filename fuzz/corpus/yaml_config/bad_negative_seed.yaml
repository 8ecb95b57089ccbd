# expect: 'seed' expected a non-negative integer, got '-1'
name: negative_seed
seed: -1
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1]]}
