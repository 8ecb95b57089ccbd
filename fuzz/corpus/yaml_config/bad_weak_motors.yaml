# expect: 'quadrotor.max_thrust_n' is too small: 4 rotors must lift
name: weak_motors
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1]]}
quadrotor: {max_thrust_n: 2}
