# Ground truth for perception and scoring (written by ../make_home.py).
objects:
  - {class: sofa, x: 3.0, y: 10.3, z: 0.5, place: living_room}
  - {class: tv, x: 3.0, y: 4.0, z: 1.0, place: living_room}
  - {class: fridge, x: 13.5, y: 10.6, z: 1.8, place: kitchen}
  - {class: oven, x: 9.0, y: 10.6, z: 0.9, place: kitchen}
  - {class: "dining table", x: 18.0, y: 8.0, z: 0.75, place: dining_room}
  - {class: "washing machine", x: 24.5, y: 10.6, z: 0.9, place: laundry_room}
  - {class: car, x: 32.5, y: 8.5, z: 1.4, place: garage}
  - {class: charger, x: 1.5, y: -10.8, z: 0.3, place: charging_pad}
  - {class: bed, x: 8.5, y: -9.8, z: 0.5, place: master_bedroom}
  - {class: "toy box", x: 16.0, y: -10.5, z: 0.5, place: kids_room}
  - {class: bed, x: 14.0, y: -10.0, z: 0.5, place: kids_room}
  - {class: toilet, x: 22.0, y: -10.6, z: 0.4, place: bathroom}
  - {class: armchair, x: 27.5, y: -10.0, z: 0.5, place: grandpa_room}
  - {class: desk, x: 34.0, y: -10.5, z: 0.75, place: home_office}
  - {class: plant, x: 18.0, y: 2.6, z: 0.6, place: hallway}
