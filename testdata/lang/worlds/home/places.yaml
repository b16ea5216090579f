# Destinations in the schema of the official sil_config.yaml (written by ../make_home.py).
destinations:
  hallway:
    display_name: "Hallway"
    aliases: ["hall", "landing"]
    coords: {x: 18.0, y: 0.0, z: 0.0}
    type: corridor
    radius: 2.0
  living_room:
    display_name: "Living Room"
    aliases: ["lounge", "front room", "tv room"]
    coords: {x: 3.0, y: 7.5, z: 0.0}
    type: living_room
    radius: 3.0
  kitchen:
    display_name: "Kitchen"
    aliases: ["kitchenette"]
    coords: {x: 11.0, y: 7.5, z: 0.0}
    type: kitchen
    radius: 3.0
  dining_room:
    display_name: "Dining Room"
    aliases: ["dinner table"]
    coords: {x: 18.0, y: 7.5, z: 0.0}
    type: dining
    radius: 3.0
  laundry_room:
    display_name: "Laundry Room"
    aliases: ["utility room", "laundry"]
    coords: {x: 24.5, y: 7.0, z: 0.0}
    type: laundry
    radius: 2.5
  garage:
    display_name: "Garage"
    aliases: ["car port"]
    coords: {x: 32.5, y: 7.5, z: 0.0}
    type: garage
    radius: 3.5
  charging_pad:
    display_name: "Charging Pad"
    aliases: ["dock", "robot corner"]
    coords: {x: 1.5, y: -6.5, z: 0.0}
    type: charging
    radius: 2.0
  master_bedroom:
    display_name: "Master Bedroom"
    aliases: ["main bedroom", "parents' room"]
    coords: {x: 8.5, y: -7.0, z: 0.0}
    type: bedroom
    radius: 3.0
  kids_room:
    display_name: "Kids' Room"
    aliases: ["children's room", "playroom"]
    coords: {x: 16.0, y: -7.0, z: 0.0}
    type: bedroom
    radius: 3.0
  bathroom:
    display_name: "Bathroom"
    aliases: ["loo", "washroom"]
    coords: {x: 22.0, y: -7.0, z: 0.0}
    type: bathroom
    radius: 2.0
  grandpa_room:
    display_name: "Grandpa's Room"
    aliases: ["granddad's room", "guest room"]
    coords: {x: 27.5, y: -7.0, z: 0.0}
    type: bedroom
    radius: 2.5
  home_office:
    display_name: "Home Office"
    aliases: ["study", "workroom"]
    coords: {x: 34.0, y: -7.0, z: 0.0}
    type: office
    radius: 3.0
