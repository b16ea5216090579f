#!/usr/bin/env python3
"""Writes the `school` world (bench/worlds/school/): a school on the
warehouse's floor plan (rooms north and south of one hallway), with a
school's place names and objects.

It exists to measure long deployments (issue 19) in a building that
neither the deployment generator nor the agent was developed on: it was
written, generated and run once, after the last change to either. Run it
from anywhere: python3 make_school.py
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "testdata", "lang", "worlds"))
from make_warehouse import main  # noqa: E402

# key, display name, aliases, type, north?, x0, x1, door x, place (x, y), radius
ROOMS = [
    ("main_office", "Main Office", ["front office", "office"], "office", True, -1.5, 7.5, 3.0, (3.0, 7.5), 3.0),
    ("library", "Library", ["reading room"], "library", True, 7.5, 15.5, 11.5, (11.5, 7.5), 3.0),
    ("art_studio", "Art Studio", ["art class"], "classroom", True, 15.5, 21.5, 18.5, (18.5, 7.0), 2.5),
    ("music_hall", "Music Hall", ["band practice"], "classroom", True, 21.5, 29.5, 25.5, (25.5, 7.5), 3.0),
    ("science_lab", "Science Lab", ["chemistry lab", "lab"], "lab", True, 29.5, 37.5, 33.5, (33.5, 7.5), 3.0),
    ("janitor_closet", "Janitor's Closet", ["cleaning closet"], "storage", False, -1.5, 4.5, 1.5, (1.5, -6.5), 2.0),
    ("cafeteria", "Cafeteria", ["lunch hall", "canteen"], "kitchen", False, 4.5, 11.5, 8.0, (8.0, -7.0), 3.0),
    ("gym", "Gym", ["gymnasium", "sports hall"], "gym", False, 11.5, 18.5, 15.0, (15.0, -7.0), 3.0),
    ("nurse_office", "Nurse's Office", ["sick bay"], "office", False, 18.5, 23.5, 21.0, (21.0, -7.0), 2.0),
    ("principal_office", "Mr. Haddad's Office", ["principal's office", "head teacher's office"], "office", False, 23.5, 30.5, 27.0, (27.0, -7.0), 2.5),
    ("computer_lab", "Computer Lab", ["it suite"], "lab", False, 30.5, 37.5, 34.0, (34.0, -7.0), 3.0),
]
HALL = ("main_hallway", "Main Hallway", ["hallway", "corridor"], "corridor", (18.0, 0.0), 2.0)

# class, x, y, z, place, footprint (half width, half depth) drawn as an obstacle or None
OBJECTS = [
    ("desk", 3.0, 10.0, 0.75, "main_office", (1.5, 0.5)),
    ("printer", 0.0, 4.5, 0.9, "main_office", (0.4, 0.4)),
    ("bookshelf", 9.0, 10.6, 1.8, "library", (1.5, 0.4)),
    ("bookshelf", 14.0, 10.6, 1.8, "library", (1.5, 0.4)),
    ("table", 11.5, 9.8, 0.75, "library", (1.0, 0.5)),
    ("easel", 18.5, 9.5, 1.5, "art_studio", (0.4, 0.4)),
    ("piano", 25.5, 10.0, 1.0, "music_hall", (1.0, 0.6)),
    ("drum", 28.0, 5.5, 0.6, "music_hall", None),
    ("microscope", 33.5, 10.6, 1.0, "science_lab", None),
    ("sink", 36.5, 5.5, 0.9, "science_lab", None),
    ("bucket", 1.5, -10.5, 0.4, "janitor_closet", None),
    ("table", 8.0, -9.5, 0.75, "cafeteria", (1.5, 0.6)),
    ("fridge", 5.3, -10.6, 0.9, "cafeteria", (0.5, 0.5)),
    ("ball", 15.0, -9.0, 0.2, "gym", None),
    ("bed", 21.0, -10.0, 0.6, "nurse_office", (0.5, 1.0)),
    ("desk", 27.0, -10.5, 0.75, "principal_office", (1.0, 0.5)),
    ("computer", 33.0, -10.5, 0.9, "computer_lab", None),
    ("computer", 35.5, -10.5, 0.9, "computer_lab", None),
    ("fire extinguisher", 18.0, 2.6, 0.5, "main_hallway", None),
]

if __name__ == "__main__":
    main("school", ROOMS, HALL, OBJECTS, "make_school.py", base=HERE)
