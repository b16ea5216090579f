#!/usr/bin/env python3
"""Writes the `library` test world (testdata/lang/worlds/library/): a
public library on the warehouse's floor plan (rooms north and south of one
main hall), with a library's place names: two study rooms named by a
number and a letter (sharing a room type), the head librarian's office
with a title and a possessive, a children's corner, an archive, a charging
nook people call "base", and a library's objects.

It exists for the fourth frozen language set (frozen4.yaml), written in
one sitting before anything was measured in it. Run it from anywhere:
python3 make_library.py
"""
from make_warehouse import main

# key, display name, aliases, type, north?, x0, x1, door x, place (x, y), radius
ROOMS = [
    ("circulation_desk", "Circulation Desk", ["checkout desk", "returns"], "reception", True, -1.5, 7.5, 3.0, (3.0, 7.5), 3.0),
    ("reading_room", "Reading Room", ["quiet room", "periodicals"], "reading", True, 7.5, 15.5, 11.5, (11.5, 7.5), 3.0),
    ("childrens_corner", "Children's Corner", ["kids section", "story room"], "children", True, 15.5, 21.5, 18.5, (18.5, 7.0), 2.5),
    ("computer_lab", "Computer Lab", ["pc room", "media lab"], "lab", True, 21.5, 29.5, 25.5, (25.5, 7.5), 3.0),
    ("archive", "Archive", ["special collections", "stacks"], "storage", True, 29.5, 37.5, 33.5, (33.5, 7.5), 3.0),
    ("charging_nook", "Charging Nook", ["base", "charging spot"], "charging", False, -1.5, 4.5, 1.5, (1.5, -6.5), 2.0),
    ("study_room_3a", "Study Room 3A", ["first study room"], "study_room", False, 4.5, 11.5, 8.0, (8.0, -7.0), 3.0),
    ("study_room_3b", "Study Room 3B", ["second study room"], "study_room", False, 11.5, 18.5, 15.0, (15.0, -7.0), 3.0),
    ("print_room", "Print Room", ["copy corner", "printers"], "print_room", False, 18.5, 23.5, 21.0, (21.0, -7.0), 2.0),
    ("adeyemi_office", "Mr. Adeyemi's Office", ["head librarian's office", "librarian office"], "office", False, 23.5, 30.5, 27.0, (27.0, -7.0), 2.5),
    ("auditorium", "Auditorium", ["lecture hall", "events room"], "event_hall", False, 30.5, 37.5, 34.0, (34.0, -7.0), 3.0),
]
HALL = ("main_hall", "Main Hall", ["atrium", "hall"], "lobby", (18.0, 0.0), 2.0)

# class, x, y, z, place, footprint (half width, half depth) drawn as an obstacle or None
OBJECTS = [
    ("desk", 3.0, 10.0, 0.9, "circulation_desk", (1.5, 0.5)),
    ("book cart", 5.5, 9.0, 0.9, "circulation_desk", (0.4, 0.3)),
    ("armchair", 10.0, 10.0, 0.5, "reading_room", (0.5, 0.5)),
    ("newspaper rack", 14.0, 10.6, 1.2, "reading_room", (0.6, 0.3)),
    ("beanbag", 18.5, 9.5, 0.4, "childrens_corner", (0.5, 0.5)),
    ("computer", 24.0, 10.3, 1.0, "computer_lab", None),
    ("computer", 27.0, 10.3, 1.0, "computer_lab", None),
    ("shelf", 33.5, 10.8, 1.8, "archive", (2.5, 0.4)),
    ("charger", 1.5, -10.8, 0.3, "charging_nook", None),
    ("table", 8.0, -10.0, 0.75, "study_room_3a", (1.0, 0.6)),
    ("whiteboard", 5.2, -8.0, 1.5, "study_room_3a", None),
    ("table", 15.0, -10.0, 0.75, "study_room_3b", (1.0, 0.6)),
    ("printer", 21.0, -10.5, 1.0, "print_room", (0.4, 0.4)),
    ("desk", 27.0, -10.5, 0.75, "adeyemi_office", (1.0, 0.5)),
    ("podium", 34.0, -10.0, 1.2, "auditorium", (0.4, 0.4)),
    ("plant", 18.0, 2.6, 0.6, "main_hall", None),
]

if __name__ == "__main__":
    main("library", ROOMS, HALL, OBJECTS, "make_library.py")
