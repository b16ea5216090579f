# Four spots far apart on the mapped campus paths, and the start between
# them, chosen for this test corpus from the map's free cells.
destinations:
  north_end:
    display_name: "North end"
    coords: {x: 52.44, y: 90.44, z: 0.0}
  south_end:
    display_name: "South end"
    coords: {x: 39.24, y: -116.36, z: 0.0}
  east_end:
    display_name: "East end"
    coords: {x: 117.96, y: 1.72, z: 0.0}
  west_end:
    display_name: "West end"
    coords: {x: -8.68, y: -5.48, z: 0.0}
