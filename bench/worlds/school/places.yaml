# Destinations in the schema of the official sil_config.yaml (written by ../make_school.py).
destinations:
  main_hallway:
    display_name: "Main Hallway"
    aliases: ["hallway", "corridor"]
    coords: {x: 18.0, y: 0.0, z: 0.0}
    type: corridor
    radius: 2.0
  main_office:
    display_name: "Main Office"
    aliases: ["front office", "office"]
    coords: {x: 3.0, y: 7.5, z: 0.0}
    type: office
    radius: 3.0
  library:
    display_name: "Library"
    aliases: ["reading room"]
    coords: {x: 11.5, y: 7.5, z: 0.0}
    type: library
    radius: 3.0
  art_studio:
    display_name: "Art Studio"
    aliases: ["art class"]
    coords: {x: 18.5, y: 7.0, z: 0.0}
    type: classroom
    radius: 2.5
  music_hall:
    display_name: "Music Hall"
    aliases: ["band practice"]
    coords: {x: 25.5, y: 7.5, z: 0.0}
    type: classroom
    radius: 3.0
  science_lab:
    display_name: "Science Lab"
    aliases: ["chemistry lab", "lab"]
    coords: {x: 33.5, y: 7.5, z: 0.0}
    type: lab
    radius: 3.0
  janitor_closet:
    display_name: "Janitor's Closet"
    aliases: ["cleaning closet"]
    coords: {x: 1.5, y: -6.5, z: 0.0}
    type: storage
    radius: 2.0
  cafeteria:
    display_name: "Cafeteria"
    aliases: ["lunch hall", "canteen"]
    coords: {x: 8.0, y: -7.0, z: 0.0}
    type: kitchen
    radius: 3.0
  gym:
    display_name: "Gym"
    aliases: ["gymnasium", "sports hall"]
    coords: {x: 15.0, y: -7.0, z: 0.0}
    type: gym
    radius: 3.0
  nurse_office:
    display_name: "Nurse's Office"
    aliases: ["sick bay"]
    coords: {x: 21.0, y: -7.0, z: 0.0}
    type: office
    radius: 2.0
  principal_office:
    display_name: "Mr. Haddad's Office"
    aliases: ["principal's office", "head teacher's office"]
    coords: {x: 27.0, y: -7.0, z: 0.0}
    type: office
    radius: 2.5
  computer_lab:
    display_name: "Computer Lab"
    aliases: ["it suite"]
    coords: {x: 34.0, y: -7.0, z: 0.0}
    type: lab
    radius: 3.0
