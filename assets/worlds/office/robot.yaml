# The simulated robot of the office world (generated; do not edit).
radius: 0.25
max_linear_speed: 1.0
default_linear_speed: 0.5
max_angular_speed: 1.5
start: {x: 0.0, y: 0.0, yaw: 0.0}
camera: {hfov_deg: 69.4, range_m: 6.0, width: 640, height: 480, mount_height_m: 1.0}
