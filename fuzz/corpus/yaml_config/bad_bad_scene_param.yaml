# expect: 'scene.params' scene 'flat' has no parameter 'trees'; allowed: size_m, reflectivity
name: bad_scene_param
scene: {type: flat, params: {trees: 300}}
trajectory: {waypoints: [[0, 0, 1]]}
