# Destinations in the schema of the official sil_config.yaml (written by ../make_clinic.py).
destinations:
  main_corridor:
    display_name: "Main Corridor"
    aliases: ["corridor", "hallway"]
    coords: {x: 18.0, y: 0.0, z: 0.0}
    type: corridor
    radius: 2.0
  reception:
    display_name: "Reception"
    aliases: ["front desk", "entrance"]
    coords: {x: 3.0, y: 7.5, z: 0.0}
    type: reception
    radius: 3.0
  waiting_room:
    display_name: "Waiting Room"
    aliases: ["waiting area"]
    coords: {x: 11.5, y: 7.5, z: 0.0}
    type: waiting
    radius: 3.0
  pharmacy:
    display_name: "Pharmacy"
    aliases: ["dispensary"]
    coords: {x: 18.5, y: 7.0, z: 0.0}
    type: pharmacy
    radius: 2.5
  radiology:
    display_name: "Radiology"
    aliases: ["x-ray room", "imaging"]
    coords: {x: 25.5, y: 7.5, z: 0.0}
    type: imaging
    radius: 3.0
  pathology_lab:
    display_name: "Pathology Lab"
    aliases: ["blood lab", "lab"]
    coords: {x: 33.5, y: 7.5, z: 0.0}
    type: lab
    radius: 3.0
  docking_bay:
    display_name: "Docking Bay"
    aliases: ["charger", "home"]
    coords: {x: 1.5, y: -6.5, z: 0.0}
    type: charging
    radius: 2.0
  ward_a:
    display_name: "Ward A"
    aliases: ["east ward"]
    coords: {x: 8.0, y: -7.0, z: 0.0}
    type: ward
    radius: 3.0
  ward_b:
    display_name: "Ward B"
    aliases: ["west ward"]
    coords: {x: 15.0, y: -7.0, z: 0.0}
    type: ward
    radius: 3.0
  nurses_station:
    display_name: "Nurses' Station"
    aliases: ["nurse station", "nursing desk"]
    coords: {x: 21.0, y: -7.0, z: 0.0}
    type: office
    radius: 2.0
  okafor_office:
    display_name: "Dr. Okafor's Office"
    aliases: ["consulting room", "doctor's office"]
    coords: {x: 27.0, y: -7.0, z: 0.0}
    type: office
    radius: 2.5
  supply_room:
    display_name: "Supply Room"
    aliases: ["storeroom", "supplies"]
    coords: {x: 34.0, y: -7.0, z: 0.0}
    type: storage
    radius: 3.0
