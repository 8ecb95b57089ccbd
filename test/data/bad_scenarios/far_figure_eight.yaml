# expect: 'trajectory.center' must have finite coordinates within ±10000 m (10 km)
# expect: 'trajectory.size_m' must be a list of 2 numbers in (0, 10000] m [x, y]
name: far_figure_eight
scene: {type: flat}
trajectory: {type: figure_eight, center: [1e300, 0, 1], size_m: [1e9, 5]}
