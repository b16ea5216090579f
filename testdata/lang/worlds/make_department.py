#!/usr/bin/env python3
"""Writes the `department` test world (testdata/lang/worlds/department/):
a university department's floor on the warehouse's floor plan (rooms north
and south of one corridor), with such a floor's place names: a professor's
lab with a title and a possessive ("Prof. Kim's Lab"), rooms named by their
numbers ("Room 204", "Room 206", sharing a room type), a lettered seminar
room, two restrooms of one type, the dean's office, and a charging bay
people call "the depot".

It exists for the fourth development part (dev4.yaml). Run it from
anywhere: python3 make_department.py
"""
from make_warehouse import main

# key, display name, aliases, type, north?, x0, x1, door x, place (x, y), radius
ROOMS = [
    ("front_office", "Front Office", ["reception", "secretary's office"], "reception", True, -1.5, 6.5, 2.5, (2.5, 7.5), 3.0),
    ("kim_lab", "Prof. Kim's Lab", ["vision lab", "kim lab"], "lab", True, 6.5, 14.5, 10.5, (10.5, 7.5), 3.0),
    ("room_204", "Room 204", ["big classroom"], "classroom", True, 14.5, 21.5, 18.0, (18.0, 7.5), 3.0),
    ("room_206", "Room 206", ["small classroom"], "classroom", True, 21.5, 27.5, 24.5, (24.5, 7.5), 2.5),
    ("seminar_room_b", "Seminar Room B", ["seminar room", "reading group room"], "seminar", True, 27.5, 37.5, 32.5, (32.5, 7.5), 3.0),
    ("robot_bay", "Robot Bay", ["depot", "charging bay"], "charging", False, -1.5, 4.5, 1.5, (1.5, -6.5), 2.0),
    ("mens_restroom", "Men's Restroom", ["gents"], "restroom", False, 4.5, 9.5, 7.0, (7.0, -7.0), 2.0),
    ("womens_restroom", "Women's Restroom", ["ladies"], "restroom", False, 9.5, 14.5, 12.0, (12.0, -7.0), 2.0),
    ("mail_room", "Mail Room", ["post room", "mailboxes"], "mail", False, 14.5, 19.5, 17.0, (17.0, -7.0), 2.0),
    ("student_lounge", "Student Lounge", ["common room", "grad lounge"], "lounge", False, 19.5, 26.5, 23.0, (23.0, -7.0), 3.0),
    ("server_room", "Server Room", ["machine room"], "server", False, 26.5, 31.5, 29.0, (29.0, -7.0), 2.0),
    ("dean_office", "Dean's Office", ["office of the dean"], "office", False, 31.5, 37.5, 34.5, (34.5, -7.0), 2.5),
]
HALL = ("corridor", "Corridor", ["hallway", "hall"], "corridor", (18.0, 0.0), 2.0)

# class, x, y, z, place, footprint (half width, half depth) drawn as an obstacle or None
OBJECTS = [
    ("desk", 2.5, 10.3, 0.75, "front_office", (1.2, 0.5)),
    ("robot arm", 10.5, 10.3, 1.0, "kim_lab", (0.5, 0.5)),
    ("projector", 18.0, 10.8, 2.5, "room_204", None),
    ("whiteboard", 24.5, 10.9, 1.5, "room_206", None),
    ("table", 32.5, 9.6, 0.75, "seminar_room_b", (1.5, 0.8)),
    ("charger", 1.5, -10.8, 0.3, "robot_bay", None),
    ("sink", 7.0, -10.6, 0.9, "mens_restroom", (0.4, 0.3)),
    ("sink", 12.0, -10.6, 0.9, "womens_restroom", (0.4, 0.3)),
    ("mailbox", 17.0, -10.7, 1.2, "mail_room", (1.0, 0.3)),
    ("couch", 23.0, -10.3, 0.5, "student_lounge", (1.2, 0.5)),
    ("coffee machine", 25.8, -8.0, 1.0, "student_lounge", (0.3, 0.3)),
    ("server rack", 29.0, -10.5, 2.0, "server_room", (1.0, 0.5)),
    ("desk", 34.5, -10.5, 0.75, "dean_office", (1.0, 0.5)),
    ("plant", 18.0, 2.6, 0.6, "corridor", None),
]

if __name__ == "__main__":
    main("department", ROOMS, HALL, OBJECTS, "make_department.py")
