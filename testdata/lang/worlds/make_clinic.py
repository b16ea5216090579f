#!/usr/bin/env python3
"""Writes the `clinic` test world (testdata/lang/worlds/clinic/): an
outpatient clinic on the warehouse's floor plan (rooms north and south of
one corridor), with a clinic's place names: wards that share a room type, a
nurses' station with an apostrophe, a doctor's office with a title, a
docking bay that people call "home", and a clinic's objects.

It exists for the second frozen language set (frozen2.yaml), written before
anything was measured in it. Run it from anywhere: python3 make_clinic.py
"""
from make_warehouse import main

# key, display name, aliases, type, north?, x0, x1, door x, place (x, y), radius
ROOMS = [
    ("reception", "Reception", ["front desk", "entrance"], "reception", True, -1.5, 7.5, 3.0, (3.0, 7.5), 3.0),
    ("waiting_room", "Waiting Room", ["waiting area"], "waiting", True, 7.5, 15.5, 11.5, (11.5, 7.5), 3.0),
    ("pharmacy", "Pharmacy", ["dispensary"], "pharmacy", True, 15.5, 21.5, 18.5, (18.5, 7.0), 2.5),
    ("radiology", "Radiology", ["x-ray room", "imaging"], "imaging", True, 21.5, 29.5, 25.5, (25.5, 7.5), 3.0),
    ("pathology_lab", "Pathology Lab", ["blood lab", "lab"], "lab", True, 29.5, 37.5, 33.5, (33.5, 7.5), 3.0),
    ("docking_bay", "Docking Bay", ["charger", "home"], "charging", False, -1.5, 4.5, 1.5, (1.5, -6.5), 2.0),
    ("ward_a", "Ward A", ["east ward"], "ward", False, 4.5, 11.5, 8.0, (8.0, -7.0), 3.0),
    ("ward_b", "Ward B", ["west ward"], "ward", False, 11.5, 18.5, 15.0, (15.0, -7.0), 3.0),
    ("nurses_station", "Nurses' Station", ["nurse station", "nursing desk"], "office", False, 18.5, 23.5, 21.0, (21.0, -7.0), 2.0),
    ("okafor_office", "Dr. Okafor's Office", ["consulting room", "doctor's office"], "office", False, 23.5, 30.5, 27.0, (27.0, -7.0), 2.5),
    ("supply_room", "Supply Room", ["storeroom", "supplies"], "storage", False, 30.5, 37.5, 34.0, (34.0, -7.0), 3.0),
]
HALL = ("main_corridor", "Main Corridor", ["corridor", "hallway"], "corridor", (18.0, 0.0), 2.0)

# class, x, y, z, place, footprint (half width, half depth) drawn as an obstacle or None
OBJECTS = [
    ("desk", 3.0, 10.0, 0.75, "reception", (1.5, 0.5)),
    ("computer", 3.0, 10.3, 0.9, "reception", None),
    ("plant", 0.0, 4.5, 0.6, "reception", None),
    ("chair", 9.0, 9.5, 0.45, "waiting_room", None),
    ("chair", 11.5, 9.5, 0.45, "waiting_room", None),
    ("chair", 14.0, 9.5, 0.45, "waiting_room", None),
    ("wheelchair", 13.5, 5.0, 0.5, "waiting_room", (0.4, 0.4)),
    ("cabinet", 18.5, 10.8, 1.2, "pharmacy", (1.5, 0.4)),
    ("fridge", 20.5, 5.0, 0.9, "pharmacy", (0.4, 0.4)),
    ("scanner", 25.5, 9.5, 1.0, "radiology", (1.2, 0.8)),
    ("microscope", 33.5, 10.6, 1.0, "pathology_lab", None),
    ("bench", 33.5, 10.7, 0.9, "pathology_lab", (2.5, 0.4)),
    ("sink", 36.5, 5.5, 0.9, "pathology_lab", None),
    ("charger", 1.5, -10.8, 0.3, "docking_bay", None),
    ("bed", 6.0, -10.0, 0.6, "ward_a", (0.5, 1.0)),
    ("bed", 10.0, -10.0, 0.6, "ward_a", (0.5, 1.0)),
    ("bed", 13.0, -10.0, 0.6, "ward_b", (0.5, 1.0)),
    ("bed", 17.0, -10.0, 0.6, "ward_b", (0.5, 1.0)),
    ("trolley", 21.0, -10.5, 0.9, "nurses_station", (0.4, 0.3)),
    ("desk", 27.0, -10.5, 0.75, "okafor_office", (1.0, 0.5)),
    ("bookshelf", 29.8, -6.0, 1.6, "okafor_office", (0.3, 1.0)),
    ("shelf", 32.0, -10.5, 1.5, "supply_room", (1.0, 0.4)),
    ("box", 36.0, -5.0, 0.3, "supply_room", (0.3, 0.3)),
    ("fire extinguisher", 18.0, 2.6, 0.5, "main_corridor", None),
]

if __name__ == "__main__":
    main("clinic", ROOMS, HALL, OBJECTS, "make_clinic.py")
