# Ground truth for perception and scoring (written by ../make_museum.py).
objects:
  - {class: desk, x: 3.0, y: 10.0, z: 0.9, place: ticket_office}
  - {class: bench, x: 11.5, y: 9.0, z: 0.45, place: gallery_1}
  - {class: painting, x: 11.5, y: 10.9, z: 1.6, place: gallery_1}
  - {class: "display case", x: 18.5, y: 10.0, z: 1.0, place: gallery_2}
  - {class: statue, x: 24.0, y: 9.5, z: 1.8, place: sculpture_hall}
  - {class: table, x: 32.0, y: 9.5, z: 0.75, place: cafe}
  - {class: "coffee machine", x: 36.5, y: 10.5, z: 1.2, place: cafe}
  - {class: charger, x: 1.5, y: -10.8, z: 0.3, place: charging_closet}
  - {class: "coat rack", x: 8.0, y: -10.0, z: 1.7, place: cloakroom}
  - {class: whiteboard, x: 15.0, y: -10.9, z: 1.5, place: education_room}
  - {class: chair, x: 14.0, y: -9.0, z: 0.45, place: education_room}
  - {class: microscope, x: 21.0, y: -10.5, z: 1.0, place: restoration_lab}
  - {class: desk, x: 27.0, y: -10.5, z: 0.75, place: haas_office}
  - {class: shelf, x: 34.0, y: -10.8, z: 1.5, place: museum_shop}
  - {class: plant, x: 18.0, y: 2.6, z: 0.6, place: entrance_hall}
