# The simulated robot of the department world (written by ../make_department.py).
radius: 0.3
max_linear_speed: 1.2
default_linear_speed: 0.6
max_angular_speed: 1.2
start: {x: 0.0, y: 0.0, yaw: 0.0}
camera: {hfov_deg: 69.4, range_m: 6.0, width: 640, height: 480, mount_height_m: 1.0}
