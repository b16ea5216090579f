radius: 0.2
start: {x: 50.6, y: -1.72, yaw: 0.0}
