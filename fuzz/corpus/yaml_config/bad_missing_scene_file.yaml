# expect: 'scene.file' cannot be opened: no file
name: missing_scene_file
scene: {file: nowhere/forest.xml}
trajectory: {waypoints: [[0, 0, 1]]}
