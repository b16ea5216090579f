# Destinations in the schema of the official sil_config.yaml (generated; do not edit).
destinations:
  corridor:
    display_name: "Corridor"
    aliases: ["hallway", "hall"]
    coords: {x: 13.0, y: 0.0, z: 0.0}
    type: corridor
    radius: 1.5
  professor_office:
    display_name: "Professor's Office"
    aliases: ["professor room", "prof office"]
    coords: {x: 1.5, y: 5.5, z: 0.0}
    type: office
    radius: 2.5
  secretary_office:
    display_name: "Secretary Office"
    aliases: ["secretary", "front office"]
    coords: {x: 6.5, y: 5.5, z: 0.0}
    type: office
    radius: 1.5
  phd_office:
    display_name: "PhD Office"
    aliases: ["phd room", "student office"]
    coords: {x: 11.5, y: 5.5, z: 0.0}
    type: office
    radius: 2.5
  postdoc_office:
    display_name: "Postdoc Office"
    aliases: ["postdoc room"]
    coords: {x: 17, y: 5.5, z: 0.0}
    type: office
    radius: 2
  meeting_room:
    display_name: "Meeting Room"
    aliases: ["conference room", "seminar room"]
    coords: {x: 23.5, y: 4, z: 0.0}
    type: meeting_room
    radius: 2
  kitchen:
    display_name: "Kitchen"
    aliases: ["coffee room", "kitchenette"]
    coords: {x: 1.75, y: -4, z: 0.0}
    type: kitchen
    radius: 2
  printing_room:
    display_name: "Printing Room"
    aliases: ["printer room", "print room", "copy room"]
    coords: {x: 6.75, y: -5.5, z: 0.0}
    type: printing_room
    radius: 1.5
  robotics_lab:
    display_name: "Robotics Lab"
    aliases: ["lab", "robot lab", "laboratory"]
    coords: {x: 13, y: -5.5, z: 0.0}
    type: lab
    radius: 3
  workshop:
    display_name: "Workshop"
    aliases: ["mechanical workshop"]
    coords: {x: 20, y: -5.5, z: 0.0}
    type: workshop
    radius: 2
  toilet:
    display_name: "Toilet"
    aliases: ["restroom", "bathroom", "wc"]
    coords: {x: 23.75, y: -5.5, z: 0.0}
    type: toilet
    radius: 0.75
  elevator:
    display_name: "Elevator"
    aliases: ["lift"]
    coords: {x: 26.25, y: -5.5, z: 0.0}
    type: elevator
    radius: 0.75
