# Destinations in the schema of the official sil_config.yaml (written by ../make_hotel.py).
destinations:
  lobby:
    display_name: "Lobby"
    aliases: ["main lobby", "hall"]
    coords: {x: 18.0, y: 0.0, z: 0.0}
    type: lobby
    radius: 2.0
  front_desk:
    display_name: "Front Desk"
    aliases: ["reception", "check-in"]
    coords: {x: 3.0, y: 7.5, z: 0.0}
    type: reception
    radius: 3.0
  lounge:
    display_name: "Lounge"
    aliases: ["lobby bar", "bar"]
    coords: {x: 11.5, y: 7.5, z: 0.0}
    type: lounge
    radius: 3.0
  gift_shop:
    display_name: "Gift Shop"
    aliases: ["souvenir shop", "shop"]
    coords: {x: 18.5, y: 7.0, z: 0.0}
    type: shop
    radius: 2.5
  restaurant:
    display_name: "Restaurant"
    aliases: ["dining room", "breakfast room"]
    coords: {x: 25.5, y: 7.5, z: 0.0}
    type: dining
    radius: 3.0
  ballroom:
    display_name: "Ballroom"
    aliases: ["banquet hall", "event hall"]
    coords: {x: 33.5, y: 7.5, z: 0.0}
    type: event_hall
    radius: 3.0
  charging_alcove:
    display_name: "Charging Alcove"
    aliases: ["charging point", "dock"]
    coords: {x: 1.5, y: -6.5, z: 0.0}
    type: charging
    radius: 2.0
  room_101:
    display_name: "Room 101"
    aliases: ["first guest room"]
    coords: {x: 8.0, y: -7.0, z: 0.0}
    type: guest_room
    radius: 3.0
  room_102:
    display_name: "Room 102"
    aliases: ["second guest room"]
    coords: {x: 15.0, y: -7.0, z: 0.0}
    type: guest_room
    radius: 3.0
  housekeeping:
    display_name: "Housekeeping"
    aliases: ["linen room", "laundry"]
    coords: {x: 21.0, y: -7.0, z: 0.0}
    type: storage
    radius: 2.0
  lindqvist_office:
    display_name: "Mrs. Lindqvist's Office"
    aliases: ["manager's office", "general manager's office"]
    coords: {x: 27.0, y: -7.0, z: 0.0}
    type: office
    radius: 2.5
  fitness_room:
    display_name: "Fitness Room"
    aliases: ["gym", "fitness centre"]
    coords: {x: 34.0, y: -7.0, z: 0.0}
    type: gym
    radius: 3.0
