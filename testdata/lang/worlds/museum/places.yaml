# Destinations in the schema of the official sil_config.yaml (written by ../make_museum.py).
destinations:
  entrance_hall:
    display_name: "Entrance Hall"
    aliases: ["foyer", "entrance"]
    coords: {x: 18.0, y: 0.0, z: 0.0}
    type: lobby
    radius: 2.0
  ticket_office:
    display_name: "Ticket Office"
    aliases: ["tickets", "box office"]
    coords: {x: 3.0, y: 7.5, z: 0.0}
    type: reception
    radius: 3.0
  gallery_1:
    display_name: "Gallery 1"
    aliases: ["first gallery", "painting gallery"]
    coords: {x: 11.5, y: 7.5, z: 0.0}
    type: gallery
    radius: 3.0
  gallery_2:
    display_name: "Gallery 2"
    aliases: ["second gallery", "photo gallery"]
    coords: {x: 18.5, y: 7.0, z: 0.0}
    type: gallery
    radius: 2.5
  sculpture_hall:
    display_name: "Sculpture Hall"
    aliases: ["statue room", "sculptures"]
    coords: {x: 25.5, y: 7.5, z: 0.0}
    type: hall
    radius: 3.0
  cafe:
    display_name: "Café"
    aliases: ["coffee shop", "cafeteria"]
    coords: {x: 33.5, y: 7.5, z: 0.0}
    type: dining
    radius: 3.0
  charging_closet:
    display_name: "Charging Closet"
    aliases: ["home base", "charger room"]
    coords: {x: 1.5, y: -6.5, z: 0.0}
    type: charging
    radius: 2.0
  cloakroom:
    display_name: "Cloakroom"
    aliases: ["coat check", "lockers"]
    coords: {x: 8.0, y: -7.0, z: 0.0}
    type: storage
    radius: 3.0
  education_room:
    display_name: "Education Room"
    aliases: ["workshop room", "classroom"]
    coords: {x: 15.0, y: -7.0, z: 0.0}
    type: classroom
    radius: 3.0
  restoration_lab:
    display_name: "Restoration Lab"
    aliases: ["conservation lab", "restoration workshop"]
    coords: {x: 21.0, y: -7.0, z: 0.0}
    type: lab
    radius: 2.0
  haas_office:
    display_name: "Dr. Haas's Office"
    aliases: ["curator's office", "curator office"]
    coords: {x: 27.0, y: -7.0, z: 0.0}
    type: office
    radius: 2.5
  museum_shop:
    display_name: "Museum Shop"
    aliases: ["gift shop", "store"]
    coords: {x: 34.0, y: -7.0, z: 0.0}
    type: shop
    radius: 3.0
