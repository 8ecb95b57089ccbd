# expect: 'groundtruth_rate_hz' with the sensor rates, a run would need about 5
# expect: GB for 3600 s of flight
# expect: at most 16 GB
name: run_memory
duration_s: 3600
physics_rate_hz: 100000
groundtruth_rate_hz: 100000
scene: {type: flat}
trajectory: {waypoints: [[0, 0, 1], [10, 0, 1]]}
