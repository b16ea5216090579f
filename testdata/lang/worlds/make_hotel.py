#!/usr/bin/env python3
"""Writes the `hotel` test world (testdata/lang/worlds/hotel/): a small
hotel on the warehouse's floor plan (rooms north and south of one lobby
hall), with a hotel's place names: two guest rooms named by their numbers
(and sharing a room type), a manager's office with a title and a
possessive, a charging alcove people call "the dock", and a hotel's objects.

It exists for the third frozen language set (frozen3.yaml), written in one
sitting before anything was measured in it. Run it from anywhere:
python3 make_hotel.py
"""
from make_warehouse import main

# key, display name, aliases, type, north?, x0, x1, door x, place (x, y), radius
ROOMS = [
    ("front_desk", "Front Desk", ["reception", "check-in"], "reception", True, -1.5, 7.5, 3.0, (3.0, 7.5), 3.0),
    ("lounge", "Lounge", ["lobby bar", "bar"], "lounge", True, 7.5, 15.5, 11.5, (11.5, 7.5), 3.0),
    ("gift_shop", "Gift Shop", ["souvenir shop", "shop"], "shop", True, 15.5, 21.5, 18.5, (18.5, 7.0), 2.5),
    ("restaurant", "Restaurant", ["dining room", "breakfast room"], "dining", True, 21.5, 29.5, 25.5, (25.5, 7.5), 3.0),
    ("ballroom", "Ballroom", ["banquet hall", "event hall"], "event_hall", True, 29.5, 37.5, 33.5, (33.5, 7.5), 3.0),
    ("charging_alcove", "Charging Alcove", ["charging point", "dock"], "charging", False, -1.5, 4.5, 1.5, (1.5, -6.5), 2.0),
    ("room_101", "Room 101", ["first guest room"], "guest_room", False, 4.5, 11.5, 8.0, (8.0, -7.0), 3.0),
    ("room_102", "Room 102", ["second guest room"], "guest_room", False, 11.5, 18.5, 15.0, (15.0, -7.0), 3.0),
    ("housekeeping", "Housekeeping", ["linen room", "laundry"], "storage", False, 18.5, 23.5, 21.0, (21.0, -7.0), 2.0),
    ("lindqvist_office", "Mrs. Lindqvist's Office", ["manager's office", "general manager's office"], "office", False, 23.5, 30.5, 27.0, (27.0, -7.0), 2.5),
    ("fitness_room", "Fitness Room", ["gym", "fitness centre"], "gym", False, 30.5, 37.5, 34.0, (34.0, -7.0), 3.0),
]
HALL = ("lobby", "Lobby", ["main lobby", "hall"], "lobby", (18.0, 0.0), 2.0)

# class, x, y, z, place, footprint (half width, half depth) drawn as an obstacle or None
OBJECTS = [
    ("desk", 3.0, 10.0, 0.9, "front_desk", (1.5, 0.5)),
    ("computer", 3.0, 10.3, 1.0, "front_desk", None),
    ("sofa", 9.5, 10.0, 0.5, "lounge", (1.0, 0.5)),
    ("piano", 14.0, 10.0, 1.0, "lounge", (0.8, 0.6)),
    ("shelf", 18.5, 10.8, 1.5, "gift_shop", (1.5, 0.4)),
    ("table", 24.0, 9.5, 0.75, "restaurant", (0.8, 0.6)),
    ("table", 27.5, 9.5, 0.75, "restaurant", (0.8, 0.6)),
    ("chair", 33.5, 9.5, 0.45, "ballroom", None),
    ("stage", 33.5, 10.8, 0.6, "ballroom", (2.5, 0.4)),
    ("charger", 1.5, -10.8, 0.3, "charging_alcove", None),
    ("bed", 8.0, -10.0, 0.6, "room_101", (1.0, 1.0)),
    ("tv", 5.2, -8.0, 1.2, "room_101", None),
    ("bed", 15.0, -10.0, 0.6, "room_102", (1.0, 1.0)),
    ("suitcase", 17.5, -5.0, 0.4, "room_102", (0.3, 0.3)),
    ("washing machine", 22.5, -10.5, 0.9, "housekeeping", (0.4, 0.4)),
    ("trolley", 19.5, -10.5, 0.9, "housekeeping", (0.4, 0.3)),
    ("desk", 27.0, -10.5, 0.75, "lindqvist_office", (1.0, 0.5)),
    ("treadmill", 34.0, -10.0, 1.2, "fitness_room", (0.5, 1.0)),
    ("plant", 18.0, 2.6, 0.6, "lobby", None),
]

if __name__ == "__main__":
    main("hotel", ROOMS, HALL, OBJECTS, "make_hotel.py")
