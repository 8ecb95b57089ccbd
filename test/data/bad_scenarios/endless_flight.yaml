# expect: 'trajectory' gives a flight of about 1000003 s (277.8 h); at most 86400 s (24 h)
name: endless_flight
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1], [10000, 0, 1]], speed_mps: 0.01, hold_s: 1}
