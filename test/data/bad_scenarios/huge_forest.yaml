# expect: 'scene.params' scene 'forest': trees must be a whole number in [0, 20000], got 1e+08
name: huge_forest
scene: {type: forest, params: {trees: 1e8}}
trajectory: {waypoints: [[0, 0, 1]]}
