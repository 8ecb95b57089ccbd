# expect: 'scene.params' scene 'field': objects must be a whole number in [0, 20000], got 2.5
name: fractional_count
scene: {type: field, params: {objects: 2.5}}
trajectory: {waypoints: [[0, 0, 1]]}
