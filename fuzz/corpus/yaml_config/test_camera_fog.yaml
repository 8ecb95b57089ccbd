# Rooms full of fog (visibility 5 m), lights on.
name: camera_fog
seed: 5
duration_s: 8
scene: {type: fog_rooms, seed: 1}
trajectory:
  type: waypoints
  waypoints: [[4.5, 4, 1.5], [22.5, 4, 1.5]]
  speed_mps: 3
  hold_s: 0.5
  yaw: velocity
sensors:
  camera:
    width: 360
    height: 270
    fog: {visibility_m: 5, airlight: 0.8}
