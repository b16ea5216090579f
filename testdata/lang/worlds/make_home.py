#!/usr/bin/env python3
"""Writes the `home` test world (testdata/lang/worlds/home/): a family
house on the warehouse's floor plan (rooms north and south of one
hallway), with a home's place names: three bedrooms sharing a room type,
one of them named with a possessive ("Grandpa's Room"), a bathroom people
call "the loo", a home office called "the study", a garage, and a charging
pad people call "the dock"; and a home's objects.

It exists for the fifth frozen language set (frozen5.yaml), written in one
sitting before anything was measured in it. Run it from anywhere:
python3 make_home.py
"""
from make_warehouse import main

# key, display name, aliases, type, north?, x0, x1, door x, place (x, y), radius
ROOMS = [
    ("living_room", "Living Room", ["lounge", "front room", "tv room"], "living_room", True, -1.5, 7.5, 3.0, (3.0, 7.5), 3.0),
    ("kitchen", "Kitchen", ["kitchenette"], "kitchen", True, 7.5, 14.5, 11.0, (11.0, 7.5), 3.0),
    ("dining_room", "Dining Room", ["dinner table"], "dining", True, 14.5, 21.5, 18.0, (18.0, 7.5), 3.0),
    ("laundry_room", "Laundry Room", ["utility room", "laundry"], "laundry", True, 21.5, 27.5, 24.5, (24.5, 7.0), 2.5),
    ("garage", "Garage", ["car port"], "garage", True, 27.5, 37.5, 32.5, (32.5, 7.5), 3.5),
    ("charging_pad", "Charging Pad", ["dock", "robot corner"], "charging", False, -1.5, 4.5, 1.5, (1.5, -6.5), 2.0),
    ("master_bedroom", "Master Bedroom", ["main bedroom", "parents' room"], "bedroom", False, 4.5, 12.5, 8.5, (8.5, -7.0), 3.0),
    ("kids_room", "Kids' Room", ["children's room", "playroom"], "bedroom", False, 12.5, 19.5, 16.0, (16.0, -7.0), 3.0),
    ("bathroom", "Bathroom", ["loo", "washroom"], "bathroom", False, 19.5, 24.5, 22.0, (22.0, -7.0), 2.0),
    ("grandpa_room", "Grandpa's Room", ["granddad's room", "guest room"], "bedroom", False, 24.5, 30.5, 27.5, (27.5, -7.0), 2.5),
    ("home_office", "Home Office", ["study", "workroom"], "office", False, 30.5, 37.5, 34.0, (34.0, -7.0), 3.0),
]
HALL = ("hallway", "Hallway", ["hall", "landing"], "corridor", (18.0, 0.0), 2.0)

# class, x, y, z, place, footprint (half width, half depth) drawn as an obstacle or None
OBJECTS = [
    ("sofa", 3.0, 10.3, 0.5, "living_room", (1.5, 0.5)),
    ("tv", 3.0, 4.0, 1.0, "living_room", None),
    ("fridge", 13.5, 10.6, 1.8, "kitchen", (0.4, 0.4)),
    ("oven", 9.0, 10.6, 0.9, "kitchen", (0.4, 0.4)),
    ("dining table", 18.0, 8.0, 0.75, "dining_room", (1.2, 0.6)),
    ("washing machine", 24.5, 10.6, 0.9, "laundry_room", (0.4, 0.4)),
    ("car", 32.5, 8.5, 1.4, "garage", (1.0, 2.0)),
    ("charger", 1.5, -10.8, 0.3, "charging_pad", None),
    ("bed", 8.5, -9.8, 0.5, "master_bedroom", (1.0, 1.0)),
    ("toy box", 16.0, -10.5, 0.5, "kids_room", (0.5, 0.3)),
    ("bed", 14.0, -10.0, 0.5, "kids_room", (0.5, 0.9)),
    ("toilet", 22.0, -10.6, 0.4, "bathroom", (0.3, 0.3)),
    ("armchair", 27.5, -10.0, 0.5, "grandpa_room", (0.5, 0.5)),
    ("desk", 34.0, -10.5, 0.75, "home_office", (1.0, 0.5)),
    ("plant", 18.0, 2.6, 0.6, "hallway", None),
]

if __name__ == "__main__":
    main("home", ROOMS, HALL, OBJECTS, "make_home.py")
