# Destinations in the schema of the official sil_config.yaml (written by ../make_warehouse.py).
destinations:
  main_hall:
    display_name: "Main Hall"
    aliases: ["warehouse floor", "hall"]
    coords: {x: 18.0, y: 0.0, z: 0.0}
    type: corridor
    radius: 2.0
  loading_bay:
    display_name: "Loading Bay"
    aliases: ["loading dock", "dock"]
    coords: {x: 4.0, y: 7.5, z: 0.0}
    type: loading_bay
    radius: 3.5
  cold_storage:
    display_name: "Cold Storage"
    aliases: ["freezer", "cold room"]
    coords: {x: 13.5, y: 7.5, z: 0.0}
    type: storage
    radius: 3.0
  aisle_a:
    display_name: "Aisle A"
    aliases: ["first aisle"]
    coords: {x: 20.5, y: 7.0, z: 0.0}
    type: aisle
    radius: 2.5
  aisle_b:
    display_name: "Aisle B"
    aliases: ["second aisle"]
    coords: {x: 26.5, y: 7.0, z: 0.0}
    type: aisle
    radius: 2.5
  packing_area:
    display_name: "Packing Area"
    aliases: ["packing station", "packing"]
    coords: {x: 33.5, y: 7.5, z: 0.0}
    type: work_area
    radius: 3.0
  charging_station:
    display_name: "Charging Station"
    aliases: ["charger", "home base", "home"]
    coords: {x: 1.5, y: -6.5, z: 0.0}
    type: charging
    radius: 2.0
  break_room:
    display_name: "Break Room"
    aliases: ["staff room", "canteen"]
    coords: {x: 7.5, y: -7.0, z: 0.0}
    type: kitchen
    radius: 2.5
  shipping_office:
    display_name: "Shipping Office"
    aliases: ["dispatch office", "dispatch"]
    coords: {x: 13.5, y: -7.0, z: 0.0}
    type: office
    radius: 2.5
  manager_office:
    display_name: "Ms. Ortiz's Office"
    aliases: ["manager's office", "manager office"]
    coords: {x: 19.5, y: -7.0, z: 0.0}
    type: office
    radius: 2.5
  quality_lab:
    display_name: "Quality Control Lab"
    aliases: ["qc lab", "inspection room"]
    coords: {x: 26.5, y: -7.0, z: 0.0}
    type: lab
    radius: 3.0
  forklift_garage:
    display_name: "Forklift Garage"
    aliases: ["garage"]
    coords: {x: 34.0, y: -7.0, z: 0.0}
    type: garage
    radius: 3.0
