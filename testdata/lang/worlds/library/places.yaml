# Destinations in the schema of the official sil_config.yaml (written by ../make_library.py).
destinations:
  main_hall:
    display_name: "Main Hall"
    aliases: ["atrium", "hall"]
    coords: {x: 18.0, y: 0.0, z: 0.0}
    type: lobby
    radius: 2.0
  circulation_desk:
    display_name: "Circulation Desk"
    aliases: ["checkout desk", "returns"]
    coords: {x: 3.0, y: 7.5, z: 0.0}
    type: reception
    radius: 3.0
  reading_room:
    display_name: "Reading Room"
    aliases: ["quiet room", "periodicals"]
    coords: {x: 11.5, y: 7.5, z: 0.0}
    type: reading
    radius: 3.0
  childrens_corner:
    display_name: "Children's Corner"
    aliases: ["kids section", "story room"]
    coords: {x: 18.5, y: 7.0, z: 0.0}
    type: children
    radius: 2.5
  computer_lab:
    display_name: "Computer Lab"
    aliases: ["pc room", "media lab"]
    coords: {x: 25.5, y: 7.5, z: 0.0}
    type: lab
    radius: 3.0
  archive:
    display_name: "Archive"
    aliases: ["special collections", "stacks"]
    coords: {x: 33.5, y: 7.5, z: 0.0}
    type: storage
    radius: 3.0
  charging_nook:
    display_name: "Charging Nook"
    aliases: ["base", "charging spot"]
    coords: {x: 1.5, y: -6.5, z: 0.0}
    type: charging
    radius: 2.0
  study_room_3a:
    display_name: "Study Room 3A"
    aliases: ["first study room"]
    coords: {x: 8.0, y: -7.0, z: 0.0}
    type: study_room
    radius: 3.0
  study_room_3b:
    display_name: "Study Room 3B"
    aliases: ["second study room"]
    coords: {x: 15.0, y: -7.0, z: 0.0}
    type: study_room
    radius: 3.0
  print_room:
    display_name: "Print Room"
    aliases: ["copy corner", "printers"]
    coords: {x: 21.0, y: -7.0, z: 0.0}
    type: print_room
    radius: 2.0
  adeyemi_office:
    display_name: "Mr. Adeyemi's Office"
    aliases: ["head librarian's office", "librarian office"]
    coords: {x: 27.0, y: -7.0, z: 0.0}
    type: office
    radius: 2.5
  auditorium:
    display_name: "Auditorium"
    aliases: ["lecture hall", "events room"]
    coords: {x: 34.0, y: -7.0, z: 0.0}
    type: event_hall
    radius: 3.0
