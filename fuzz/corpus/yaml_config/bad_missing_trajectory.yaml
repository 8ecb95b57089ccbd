# expect: 'trajectory' is required (expected a map of settings)
name: missing_trajectory
scene: {type: flat}
