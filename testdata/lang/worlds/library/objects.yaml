# Ground truth for perception and scoring (written by ../make_library.py).
objects:
  - {class: desk, x: 3.0, y: 10.0, z: 0.9, place: circulation_desk}
  - {class: "book cart", x: 5.5, y: 9.0, z: 0.9, place: circulation_desk}
  - {class: armchair, x: 10.0, y: 10.0, z: 0.5, place: reading_room}
  - {class: "newspaper rack", x: 14.0, y: 10.6, z: 1.2, place: reading_room}
  - {class: beanbag, x: 18.5, y: 9.5, z: 0.4, place: childrens_corner}
  - {class: computer, x: 24.0, y: 10.3, z: 1.0, place: computer_lab}
  - {class: computer, x: 27.0, y: 10.3, z: 1.0, place: computer_lab}
  - {class: shelf, x: 33.5, y: 10.8, z: 1.8, place: archive}
  - {class: charger, x: 1.5, y: -10.8, z: 0.3, place: charging_nook}
  - {class: table, x: 8.0, y: -10.0, z: 0.75, place: study_room_3a}
  - {class: whiteboard, x: 5.2, y: -8.0, z: 1.5, place: study_room_3a}
  - {class: table, x: 15.0, y: -10.0, z: 0.75, place: study_room_3b}
  - {class: printer, x: 21.0, y: -10.5, z: 1.0, place: print_room}
  - {class: desk, x: 27.0, y: -10.5, z: 0.75, place: adeyemi_office}
  - {class: podium, x: 34.0, y: -10.0, z: 1.2, place: auditorium}
  - {class: plant, x: 18.0, y: 2.6, z: 0.6, place: main_hall}
