destinations:
  concourse:
    display_name: "Main concourse"
    aliases: ["the concourse", "main hall", "the hall", "station hall"]
    coords: {x: 44.0, y: 17.0, z: 0.0}
    type: hall
    radius: 9.0
    # the big hall between the entrance and the platforms
  information_desk:
    display_name: "Customer information desk"
    aliases: ["info desk", "information point", "help point", "customer service desk"]
    coords: {x: 60.0, y: 15.5, z: 0.0}
    type: desk
    radius: 1.5
    # where staff answer passengers' questions
  main_entrance:
    display_name: "Main entrance"
    aliases: ["entrance hall", "front doors", "main doors", "way in"]
    coords: {x: 44.0, y: 7.5, z: 0.0}
    type: entrance
    radius: 3.5
    # the doors out to the forecourt
  ticket_machines:
    display_name: "Ticket machines"
    aliases: ["ticket machine", "self-service tickets", "TVMs"]
    coords: {x: 39.5, y: 9.0, z: 0.0}
    type: service
    radius: 1.5
    # self-service machines for buying tickets
  ticket_office:
    display_name: "Ticket office"
    aliases: ["booking office", "ticket counter", "tickets desk"]
    coords: {x: 13.5, y: 8.5, z: 0.0}
    type: office
    radius: 2.5
    # staffed counter where tickets are sold
  left_luggage:
    display_name: "Left luggage"
    aliases: ["luggage storage", "baggage storage", "bag drop", "lockers"]
    coords: {x: 19.5, y: 8.5, z: 0.0}
    type: storage
    radius: 1.8
    # where travellers leave bags for the day
  lost_property:
    display_name: "Lost property office"
    aliases: ["lost and found", "lost property"]
    coords: {x: 24.5, y: 8.5, z: 0.0}
    type: office
    radius: 1.8
    # where items found on trains are kept
  toilets_west:
    display_name: "Toilets (west, by the cafe)"
    aliases: ["west toilets", "toilets by the cafe", "toilets next to the coffee shop"]
    coords: {x: 29.0, y: 8.5, z: 0.0}
    type: toilet
    radius: 1.5
    # public toilets next to the cafe
  cafe:
    display_name: "Bean There cafe"
    aliases: ["coffee shop", "the coffee place", "Bean There", "buffet"]
    coords: {x: 34.5, y: 8.5, z: 0.0}
    type: cafe
    radius: 2.5
    # sells coffee, tea and sandwiches
  newsagent:
    display_name: "Paper Trail newsagent"
    aliases: ["paper shop", "news kiosk", "Paper Trail", "magazine shop"]
    coords: {x: 53.0, y: 8.5, z: 0.0}
    type: shop
    radius: 2.0
    # sells newspapers, magazines, snacks and drinks
  first_aid:
    display_name: "First aid room"
    aliases: ["medical room", "sick bay", "first aid"]
    coords: {x: 59.0, y: 8.5, z: 0.0}
    type: medical
    radius: 2.0
    # room with a bed and a defibrillator for the injured
  security_office:
    display_name: "Security office"
    aliases: ["security", "control room", "CCTV room", "Control"]
    coords: {x: 65.0, y: 8.5, z: 0.0}
    type: office
    radius: 2.0
    # where the security team watches the cameras
  toilets_east:
    display_name: "Toilets (east, by the workshop)"
    aliases: ["east toilets", "accessible toilets", "toilets by security"]
    coords: {x: 70.0, y: 8.5, z: 0.0}
    type: toilet
    radius: 1.5
    # public and accessible toilets at the east end
  workshop:
    display_name: "Maintenance workshop"
    aliases: ["the shed", "maintenance", "engineering depot", "fitters' room"]
    coords: {x: 80.0, y: 8.5, z: 0.0}
    type: workshop
    radius: 4.0
    # where the maintenance crew keep tools and spares
  waiting_room:
    display_name: "Waiting room"
    aliases: ["waiting area", "passenger lounge", "lounge"]
    coords: {x: 5.5, y: 8.5, z: 0.0}
    type: waiting_room
    radius: 3.0
    # heated room with seats for people waiting
  lifts:
    display_name: "Lifts"
    aliases: ["lift", "elevator", "elevators"]
    coords: {x: 3.5, y: 17.0, z: 0.0}
    type: lift
    radius: 2.0
    # lifts down to the subway, at the west end of the concourse
  escalators:
    display_name: "Escalators"
    aliases: ["escalator", "moving stairs"]
    coords: {x: 86.0, y: 17.0, z: 0.0}
    type: escalator
    radius: 2.0
    # escalators down to the subway, at the east end of the concourse
  platform_1:
    display_name: "Platform 1"
    aliases: ["platform one"]
    coords: {x: 12.5, y: 35.0, z: 0.0}
    type: platform
    radius: 5.0
  platform_1_toilets:
    display_name: "Platform 1 toilets"
    aliases: ["toilets on platform one", "platform toilets"]
    coords: {x: 12.5, y: 53.0, z: 0.0}
    type: toilet
    radius: 1.5
    # small toilet block at the far end of platform 1
  platform_2:
    display_name: "Platform 2"
    aliases: ["platform two"]
    coords: {x: 22.0, y: 35.0, z: 0.0}
    type: platform
    radius: 5.0
  platform_3:
    display_name: "Platform 3"
    aliases: ["platform three"]
    coords: {x: 32.0, y: 35.0, z: 0.0}
    type: platform
    radius: 5.0
  platform_4a:
    display_name: "Platform 4a"
    aliases: ["platform four a", "4a"]
    coords: {x: 43.0, y: 46.0, z: 0.0}
    type: platform
    radius: 5.0
    # the far, north end of platform 4
  platform_4b:
    display_name: "Platform 4b"
    aliases: ["platform four b", "4b"]
    coords: {x: 43.0, y: 30.0, z: 0.0}
    type: platform
    radius: 5.0
    # the near, south end of platform 4, by the gates
  platform_5:
    display_name: "Platform 5"
    aliases: ["platform five"]
    coords: {x: 54.0, y: 35.0, z: 0.0}
    type: platform
    radius: 5.0
  platform_6:
    display_name: "Platform 6"
    aliases: ["platform six"]
    coords: {x: 64.0, y: 35.0, z: 0.0}
    type: platform
    radius: 5.0
  taxi_rank:
    display_name: "Taxi rank"
    aliases: ["taxis", "cab rank", "taxi stand"]
    coords: {x: 78.0, y: 2.8, z: 0.0}
    type: outdoor
    radius: 4.0
    # where taxis wait outside, east of the main doors
  bike_parking:
    display_name: "Bike parking"
    aliases: ["bike racks", "cycle park", "bicycle parking"]
    coords: {x: 10.0, y: 2.8, z: 0.0}
    type: outdoor
    radius: 4.0
    # bicycle racks outside, west of the main doors
  bus_bays:
    display_name: "Bus bays"
    aliases: ["bus station", "bus stops", "bus stands"]
    coords: {x: 58.0, y: 2.8, z: 0.0}
    type: outdoor
    radius: 5.0
    # where the buses stop outside the station
