destinations:
  reception:
    display_name: "Reception"
    aliases: ["front desk", "main entrance", "front door", "entrance hall", "signing-in desk"]
    coords: {x: 13.00, y: 18.00, z: 0.0}
    type: reception
    radius: 2.5
    # where visitors sign in by the front door
  visitors_toilet:
    display_name: "Visitors' Toilet"
    aliases: ["visitor toilet", "guest toilet", "public loo", "toilet by reception"]
    coords: {x: 17.25, y: 17.50, z: 0.0}
    type: bathroom
    radius: 0.9
    # the small toilet next to reception for visitors
  room_101:
    display_name: "Room 101 (Edith Parker)"
    aliases: ["room one oh one", "Edith's room", "Mrs Parker's room", "Edie's room"]
    coords: {x: 20.50, y: 17.50, z: 0.0}
    type: bedroom
    radius: 1.8
    # Edith Parker's bedroom
  room_102:
    display_name: "Room 102 (Harold Jenkins)"
    aliases: ["room one oh two", "Harold's room", "Mr Jenkins's room", "Harry's room"]
    coords: {x: 24.50, y: 17.50, z: 0.0}
    type: bedroom
    radius: 1.8
    # Harold Jenkins's bedroom
  room_103:
    display_name: "Room 103 (Rose Okafor)"
    aliases: ["room one oh three", "Rose's room", "Mrs Okafor's room"]
    coords: {x: 28.50, y: 17.50, z: 0.0}
    type: bedroom
    radius: 1.8
    # Rose Okafor's bedroom
  assisted_bathroom:
    display_name: "Assisted Bathroom"
    aliases: ["bathroom with the hoist", "big bathroom", "tub room"]
    coords: {x: 32.00, y: 17.00, z: 0.0}
    type: bathroom
    radius: 1.3
    # the bathroom with the hoist and the big bath
  room_104:
    display_name: "Room 104 (Albert Nowak)"
    aliases: ["room one oh four", "Albert's room", "Mr Nowak's room", "Bert's room"]
    coords: {x: 35.50, y: 17.50, z: 0.0}
    type: bedroom
    radius: 1.8
    # Albert Nowak's bedroom
  room_105:
    display_name: "Room 105 (Margaret Hughes)"
    aliases: ["room one oh five", "Peggy's room", "Margaret's room", "Mrs Hughes's room"]
    coords: {x: 39.50, y: 17.50, z: 0.0}
    type: bedroom
    radius: 1.8
    # Margaret Hughes's bedroom
  quiet_lounge:
    display_name: "Quiet Lounge"
    aliases: ["little lounge", "reading room", "library corner"]
    coords: {x: 43.75, y: 18.00, z: 0.0}
    type: lounge
    radius: 2.0
    # the small lounge with no television and the bookshelves
  chapel:
    display_name: "Chapel"
    aliases: ["prayer room", "multi-faith room"]
    coords: {x: 47.90, y: 18.00, z: 0.0}
    type: chapel
    radius: 1.6
    # where the Sunday service is held
  corridor:
    display_name: "Main Corridor"
    aliases: ["hallway", "the hall", "main corridor"]
    coords: {x: 30.00, y: 12.50, z: 0.0}
    type: corridor
    radius: 3.0
    # the long corridor that joins every room
  day_room:
    display_name: "Day Room"
    aliases: ["big lounge", "TV lounge", "sitting room", "lounge with the telly"]
    coords: {x: 15.00, y: 6.00, z: 0.0}
    type: lounge
    radius: 4.0
    # the big lounge with the television and the armchairs
  dining_hall:
    display_name: "Dining Hall"
    aliases: ["dining room", "restaurant", "canteen"]
    coords: {x: 24.00, y: 6.00, z: 0.0}
    type: dining_room
    radius: 3.5
    # where residents have their meals
  pharmacy:
    display_name: "Pharmacy"
    aliases: ["medication room", "meds room", "clinic room", "drug room"]
    coords: {x: 29.50, y: 6.00, z: 0.0}
    type: pharmacy
    radius: 1.3
    # where the medicines are kept and made up
  nurses_station:
    display_name: "Nurses' Station"
    aliases: ["nurses station", "nursing station", "the station", "nurses' office"]
    coords: {x: 33.00, y: 7.50, z: 0.0}
    type: office
    radius: 1.8
    # where the nurses keep the notes and do the handover
  shower_room:
    display_name: "Shower Room"
    aliases: ["wet room", "showers", "walk-in shower"]
    coords: {x: 36.25, y: 7.00, z: 0.0}
    type: bathroom
    radius: 1.0
    # the walk-in shower
  physio_gym:
    display_name: "Physiotherapy Gym"
    aliases: ["physio", "physio room", "the gym", "rehab room"]
    coords: {x: 40.25, y: 6.00, z: 0.0}
    type: gym
    radius: 2.5
    # with the parallel bars and the exercise bike
  laundry:
    display_name: "Laundry"
    aliases: ["laundry room", "linen room"]
    coords: {x: 44.50, y: 6.00, z: 0.0}
    type: laundry
    radius: 1.4
    # where the sheets and clothes are washed
  lift_a:
    display_name: "Lift A"
    aliases: ["passenger lift", "small lift"]
    coords: {x: 46.95, y: 9.70, z: 0.0}
    type: lift
    radius: 0.8
    # the small passenger lift
  lift_b:
    display_name: "Lift B"
    aliases: ["bed lift", "service lift", "big lift"]
    coords: {x: 48.85, y: 9.70, z: 0.0}
    type: lift
    radius: 0.8
    # the big lift that takes beds and trolleys
  garden:
    display_name: "Garden"
    aliases: ["courtyard", "patio", "outside"]
    coords: {x: 5.00, y: 11.00, z: 0.0}
    type: garden
    radius: 4.5
    # outside, with the benches and the bird table
