# expect: 'scene.type' must be one of {
# expect: flat
# expect: got jungle
name: unknown_scene_type
scene: {type: jungle}
trajectory: {waypoints: [[0, 0, 1]]}
