radius: 0.2
start: {x: -7.34, y: -6.74, yaw: 0.0}
