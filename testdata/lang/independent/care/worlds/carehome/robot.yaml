radius: 0.25
max_linear_speed: 0.8
default_linear_speed: 0.4
max_angular_speed: 1.0
start: {x: 12.5, y: 17.0, yaw: 0.0}
