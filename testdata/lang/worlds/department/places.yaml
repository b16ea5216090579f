# Destinations in the schema of the official sil_config.yaml (written by ../make_department.py).
destinations:
  corridor:
    display_name: "Corridor"
    aliases: ["hallway", "hall"]
    coords: {x: 18.0, y: 0.0, z: 0.0}
    type: corridor
    radius: 2.0
  front_office:
    display_name: "Front Office"
    aliases: ["reception", "secretary's office"]
    coords: {x: 2.5, y: 7.5, z: 0.0}
    type: reception
    radius: 3.0
  kim_lab:
    display_name: "Prof. Kim's Lab"
    aliases: ["vision lab", "kim lab"]
    coords: {x: 10.5, y: 7.5, z: 0.0}
    type: lab
    radius: 3.0
  room_204:
    display_name: "Room 204"
    aliases: ["big classroom"]
    coords: {x: 18.0, y: 7.5, z: 0.0}
    type: classroom
    radius: 3.0
  room_206:
    display_name: "Room 206"
    aliases: ["small classroom"]
    coords: {x: 24.5, y: 7.5, z: 0.0}
    type: classroom
    radius: 2.5
  seminar_room_b:
    display_name: "Seminar Room B"
    aliases: ["seminar room", "reading group room"]
    coords: {x: 32.5, y: 7.5, z: 0.0}
    type: seminar
    radius: 3.0
  robot_bay:
    display_name: "Robot Bay"
    aliases: ["depot", "charging bay"]
    coords: {x: 1.5, y: -6.5, z: 0.0}
    type: charging
    radius: 2.0
  mens_restroom:
    display_name: "Men's Restroom"
    aliases: ["gents"]
    coords: {x: 7.0, y: -7.0, z: 0.0}
    type: restroom
    radius: 2.0
  womens_restroom:
    display_name: "Women's Restroom"
    aliases: ["ladies"]
    coords: {x: 12.0, y: -7.0, z: 0.0}
    type: restroom
    radius: 2.0
  mail_room:
    display_name: "Mail Room"
    aliases: ["post room", "mailboxes"]
    coords: {x: 17.0, y: -7.0, z: 0.0}
    type: mail
    radius: 2.0
  student_lounge:
    display_name: "Student Lounge"
    aliases: ["common room", "grad lounge"]
    coords: {x: 23.0, y: -7.0, z: 0.0}
    type: lounge
    radius: 3.0
  server_room:
    display_name: "Server Room"
    aliases: ["machine room"]
    coords: {x: 29.0, y: -7.0, z: 0.0}
    type: server
    radius: 2.0
  dean_office:
    display_name: "Dean's Office"
    aliases: ["office of the dean"]
    coords: {x: 34.5, y: -7.0, z: 0.0}
    type: office
    radius: 2.5
