#!/usr/bin/env python3
"""Writes the `museum` test world (testdata/lang/worlds/museum/): a small
museum on the warehouse's floor plan (rooms north and south of one
entrance hall), with a museum's place names: two galleries named by their
numbers (sharing a room type), a curator's office with a title and a
possessive, a cloakroom, a café, a charging closet people call "home
base", and a museum's objects.

It exists for the second development language set (dev2.yaml). Run it
from anywhere: python3 make_museum.py
"""
from make_warehouse import main

# key, display name, aliases, type, north?, x0, x1, door x, place (x, y), radius
ROOMS = [
    ("ticket_office", "Ticket Office", ["tickets", "box office"], "reception", True, -1.5, 7.5, 3.0, (3.0, 7.5), 3.0),
    ("gallery_1", "Gallery 1", ["first gallery", "painting gallery"], "gallery", True, 7.5, 15.5, 11.5, (11.5, 7.5), 3.0),
    ("gallery_2", "Gallery 2", ["second gallery", "photo gallery"], "gallery", True, 15.5, 21.5, 18.5, (18.5, 7.0), 2.5),
    ("sculpture_hall", "Sculpture Hall", ["statue room", "sculptures"], "hall", True, 21.5, 29.5, 25.5, (25.5, 7.5), 3.0),
    ("cafe", "Café", ["coffee shop", "cafeteria"], "dining", True, 29.5, 37.5, 33.5, (33.5, 7.5), 3.0),
    ("charging_closet", "Charging Closet", ["home base", "charger room"], "charging", False, -1.5, 4.5, 1.5, (1.5, -6.5), 2.0),
    ("cloakroom", "Cloakroom", ["coat check", "lockers"], "storage", False, 4.5, 11.5, 8.0, (8.0, -7.0), 3.0),
    ("education_room", "Education Room", ["workshop room", "classroom"], "classroom", False, 11.5, 18.5, 15.0, (15.0, -7.0), 3.0),
    ("restoration_lab", "Restoration Lab", ["conservation lab", "restoration workshop"], "lab", False, 18.5, 23.5, 21.0, (21.0, -7.0), 2.0),
    ("haas_office", "Dr. Haas's Office", ["curator's office", "curator office"], "office", False, 23.5, 30.5, 27.0, (27.0, -7.0), 2.5),
    ("museum_shop", "Museum Shop", ["gift shop", "store"], "shop", False, 30.5, 37.5, 34.0, (34.0, -7.0), 3.0),
]
HALL = ("entrance_hall", "Entrance Hall", ["foyer", "entrance"], "lobby", (18.0, 0.0), 2.0)

# class, x, y, z, place, footprint (half width, half depth) drawn as an obstacle or None
OBJECTS = [
    ("desk", 3.0, 10.0, 0.9, "ticket_office", (1.5, 0.5)),
    ("bench", 11.5, 9.0, 0.45, "gallery_1", (1.0, 0.3)),
    ("painting", 11.5, 10.9, 1.6, "gallery_1", None),
    ("display case", 18.5, 10.0, 1.0, "gallery_2", (0.6, 0.4)),
    ("statue", 24.0, 9.5, 1.8, "sculpture_hall", (0.5, 0.5)),
    ("table", 32.0, 9.5, 0.75, "cafe", (0.8, 0.6)),
    ("coffee machine", 36.5, 10.5, 1.2, "cafe", None),
    ("charger", 1.5, -10.8, 0.3, "charging_closet", None),
    ("coat rack", 8.0, -10.0, 1.7, "cloakroom", (0.4, 0.4)),
    ("whiteboard", 15.0, -10.9, 1.5, "education_room", None),
    ("chair", 14.0, -9.0, 0.45, "education_room", None),
    ("microscope", 21.0, -10.5, 1.0, "restoration_lab", None),
    ("desk", 27.0, -10.5, 0.75, "haas_office", (1.0, 0.5)),
    ("shelf", 34.0, -10.8, 1.5, "museum_shop", (1.5, 0.4)),
    ("plant", 18.0, 2.6, 0.6, "entrance_hall", None),
]

if __name__ == "__main__":
    main("museum", ROOMS, HALL, OBJECTS, "make_museum.py")
