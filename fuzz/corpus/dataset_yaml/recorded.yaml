# Recorded by radvio record.
name: small
seed: 7
drift_variant: return_to_start
length_m: 0.33333333333333331
# the estimators' radar rotation prior: the mount in radar0/radar.yaml rotated by radar_rotation_prior_error_deg (radar frame, degrees), as in the live run
estimator:
  radar_rotation_prior_error_deg: [0.33333333333333331, -80, 0.001]
# the recorded scenario's faults, applied to this undamaged stream by radvio replay
faults:
  camera_blackout: {start_s: 1.5, end_s: 2, mode: black}
  drop: {imu: 0, camera: 0.25, radar: 0.33333333333333331}
