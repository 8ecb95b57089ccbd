# expect: 'estimator.radar_rotation_prior_error_deg' must be a rotation vector [x, y, z] in degrees
# expect: 'estimator.bogus' is not a known key
name: bad_radar_prior_error
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1], [1, 0, 1]]}
estimator: {radar_rotation_prior_error_deg: [0, 200, 0], bogus: 1}
