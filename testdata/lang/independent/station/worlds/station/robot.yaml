radius: 0.3
max_linear_speed: 1.2
default_linear_speed: 0.6
max_angular_speed: 1.0
start: {x: 44.0, y: 14.0, yaw: 1.5708}
camera: {hfov_deg: 70, range_m: 8.0, fx: 457.0, fy: 457.0, cx: 320.0, cy: 240.0, width: 640, height: 480}
