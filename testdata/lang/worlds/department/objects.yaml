# Ground truth for perception and scoring (written by ../make_department.py).
objects:
  - {class: desk, x: 2.5, y: 10.3, z: 0.75, place: front_office}
  - {class: "robot arm", x: 10.5, y: 10.3, z: 1.0, place: kim_lab}
  - {class: projector, x: 18.0, y: 10.8, z: 2.5, place: room_204}
  - {class: whiteboard, x: 24.5, y: 10.9, z: 1.5, place: room_206}
  - {class: table, x: 32.5, y: 9.6, z: 0.75, place: seminar_room_b}
  - {class: charger, x: 1.5, y: -10.8, z: 0.3, place: robot_bay}
  - {class: sink, x: 7.0, y: -10.6, z: 0.9, place: mens_restroom}
  - {class: sink, x: 12.0, y: -10.6, z: 0.9, place: womens_restroom}
  - {class: mailbox, x: 17.0, y: -10.7, z: 1.2, place: mail_room}
  - {class: couch, x: 23.0, y: -10.3, z: 0.5, place: student_lounge}
  - {class: "coffee machine", x: 25.8, y: -8.0, z: 1.0, place: student_lounge}
  - {class: "server rack", x: 29.0, y: -10.5, z: 2.0, place: server_room}
  - {class: desk, x: 34.5, y: -10.5, z: 0.75, place: dean_office}
  - {class: plant, x: 18.0, y: 2.6, z: 0.6, place: corridor}
