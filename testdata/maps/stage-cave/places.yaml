# Four open spots near the corners of the cave, chosen for this test corpus
# (the south-east corner itself is a chamber no passage reaches).
destinations:
  north_west:
    display_name: "North-west chamber"
    coords: {x: -7.34, y: 7.34, z: 0.0}
  north_east:
    display_name: "North-east chamber"
    coords: {x: 6.74, y: 7.34, z: 0.0}
  south_west:
    display_name: "South-west chamber"
    aliases: ["entrance"]
    coords: {x: -7.34, y: -6.74, z: 0.0}
  south_east:
    display_name: "South-east chamber"
    coords: {x: 6.86, y: -4.91, z: 0.0}
    yaw_deg: 180
