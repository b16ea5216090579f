#!/usr/bin/env python3
"""Writes the `warehouse` test world (testdata/lang/worlds/warehouse/): a
logistics building of 40 x 24 m at 0.05 m per cell, a main hall with twelve
rooms off it, in the world-directory format of DESIGN.md section 5.

It exists so that language is measured in a building whose place names the
grammar was not written for (loading bay, cold storage, a charging station
that people call "home", a display name with a title and a possessive).
Run it from anywhere: python3 make_warehouse.py
"""
import os

RES = 0.05
ORIGIN = (-2.0, -12.0)
WIDTH, HEIGHT = 800, 480
FREE, WALL, UNKNOWN = 254, 0, 205
WALL_T = 0.15
INNER = (-1.5, -11.5, 37.5, 11.5)
HALL_Y = 3.0
DOOR_W = 1.2

# key, display name, aliases, type, north?, x0, x1, door x, place (x, y), radius
ROOMS = [
    ("loading_bay", "Loading Bay", ["loading dock", "dock"], "loading_bay", True, -1.5, 9.5, 4.0, (4.0, 7.5), 3.5),
    ("cold_storage", "Cold Storage", ["freezer", "cold room"], "storage", True, 9.5, 17.5, 13.5, (13.5, 7.5), 3.0),
    ("aisle_a", "Aisle A", ["first aisle"], "aisle", True, 17.5, 23.5, 20.5, (20.5, 7.0), 2.5),
    ("aisle_b", "Aisle B", ["second aisle"], "aisle", True, 23.5, 29.5, 26.5, (26.5, 7.0), 2.5),
    ("packing_area", "Packing Area", ["packing station", "packing"], "work_area", True, 29.5, 37.5, 33.5, (33.5, 7.5), 3.0),
    ("charging_station", "Charging Station", ["charger", "home base", "home"], "charging", False, -1.5, 4.5, 1.5, (1.5, -6.5), 2.0),
    ("break_room", "Break Room", ["staff room", "canteen"], "kitchen", False, 4.5, 10.5, 7.5, (7.5, -7.0), 2.5),
    ("shipping_office", "Shipping Office", ["dispatch office", "dispatch"], "office", False, 10.5, 16.5, 13.5, (13.5, -7.0), 2.5),
    ("manager_office", "Ms. Ortiz's Office", ["manager's office", "manager office"], "office", False, 16.5, 22.5, 19.5, (19.5, -7.0), 2.5),
    ("quality_lab", "Quality Control Lab", ["qc lab", "inspection room"], "lab", False, 22.5, 30.5, 26.5, (26.5, -7.0), 3.0),
    ("forklift_garage", "Forklift Garage", ["garage"], "garage", False, 30.5, 37.5, 34.0, (34.0, -7.0), 3.0),
]
HALL = ("main_hall", "Main Hall", ["warehouse floor", "hall"], "corridor", (18.0, 0.0), 2.0)

# class, x, y, z, place, footprint (half width, half depth) drawn as an obstacle or None
OBJECTS = [
    ("pallet", 2.0, 9.5, 0.15, "loading_bay", (0.6, 0.5)),
    ("pallet", 6.5, 9.5, 0.15, "loading_bay", (0.6, 0.5)),
    ("truck", 4.0, 10.8, 1.5, "loading_bay", None),
    ("box", 1.0, 5.5, 0.3, "loading_bay", (0.3, 0.3)),
    ("freezer", 11.0, 10.5, 1.0, "cold_storage", (0.8, 0.5)),
    ("freezer", 16.0, 10.5, 1.0, "cold_storage", (0.8, 0.5)),
    ("thermometer", 13.5, 11.2, 1.5, "cold_storage", None),
    ("shelf", 18.5, 8.0, 1.2, "aisle_a", (0.4, 2.5)),
    ("shelf", 22.5, 8.0, 1.2, "aisle_a", (0.4, 2.5)),
    ("box", 20.5, 10.5, 0.3, "aisle_a", (0.3, 0.3)),
    ("shelf", 24.5, 8.0, 1.2, "aisle_b", (0.4, 2.5)),
    ("shelf", 28.5, 8.0, 1.2, "aisle_b", (0.4, 2.5)),
    ("ladder", 26.5, 10.8, 1.0, "aisle_b", None),
    ("table", 33.5, 9.5, 0.8, "packing_area", (1.2, 0.6)),
    ("tape", 33.0, 9.5, 0.85, "packing_area", None),
    ("scale", 35.5, 5.5, 0.4, "packing_area", (0.4, 0.4)),
    ("charger", 1.5, -10.8, 0.3, "charging_station", None),
    ("fridge", 5.3, -10.6, 0.9, "break_room", (0.5, 0.5)),
    ("microwave", 8.0, -11.0, 1.0, "break_room", None),
    ("table", 8.0, -8.0, 0.75, "break_room", (0.8, 0.6)),
    ("chair", 6.8, -8.0, 0.45, "break_room", None),
    ("computer", 13.5, -10.6, 0.8, "shipping_office", None),
    ("desk", 13.5, -10.5, 0.75, "shipping_office", (1.0, 0.5)),
    ("printer", 11.3, -5.0, 0.9, "shipping_office", (0.4, 0.4)),
    ("desk", 19.5, -10.5, 0.75, "manager_office", (1.0, 0.5)),
    ("plant", 21.8, -4.0, 0.6, "manager_office", None),
    ("microscope", 26.5, -10.5, 1.0, "quality_lab", None),
    ("bench", 26.5, -10.6, 0.9, "quality_lab", (2.0, 0.4)),
    ("forklift", 34.0, -9.5, 1.2, "forklift_garage", (0.7, 1.2)),
    ("toolbox", 36.5, -5.0, 0.5, "forklift_garage", (0.3, 0.3)),
    ("fire extinguisher", 18.0, 2.6, 0.5, "main_hall", None),
]


def main(name="warehouse", rooms=ROOMS, hall=HALL, objects=OBJECTS, script="make_warehouse.py", base=None):
    """Writes world `name` of `rooms` off `hall` with `objects` (the layout
    above: rooms north and south of one hall) into `base`/`name` (`base`:
    this script's folder by default); `script` is named in the files'
    headers."""
    ROOMS, HALL, OBJECTS = rooms, hall, objects
    out = os.path.join(base or os.path.dirname(os.path.abspath(__file__)), name)
    os.makedirs(out, exist_ok=True)
    px = bytearray([UNKNOWN] * (WIDTH * HEIGHT))

    def rect(x0, y0, x1, y1, v):
        col = lambda x: min(max(round((x - ORIGIN[0]) / RES), 0), WIDTH)
        row = lambda y: min(max(round((y - ORIGIN[1]) / RES), 0), HEIGHT)
        for r in range(row(y0), row(y1)):
            top = HEIGHT - 1 - r
            for c in range(col(x0), col(x1)):
                px[top * WIDTH + c] = v

    ix0, iy0, ix1, iy1 = INNER
    rect(ix0 - 0.2, iy0 - 0.2, ix1 + 0.2, iy1 + 0.2, WALL)
    rect(ix0, iy0, ix1, iy1, FREE)
    rect(ix0, HALL_Y, ix1, HALL_Y + WALL_T, WALL)
    rect(ix0, -HALL_Y - WALL_T, ix1, -HALL_Y, WALL)
    for _, _, _, _, north, _, x1, _, _, _ in ROOMS:
        if x1 < ix1:
            y0, y1 = (HALL_Y, iy1) if north else (iy0, -HALL_Y)
            rect(x1 - WALL_T / 2, y0, x1 + WALL_T / 2, y1, WALL)
    for _, _, _, _, north, _, _, door, _, _ in ROOMS:
        y0, y1 = (HALL_Y, HALL_Y + WALL_T) if north else (-HALL_Y - WALL_T, -HALL_Y)
        rect(door - DOOR_W / 2, y0, door + DOOR_W / 2, y1, FREE)
    for _, x, y, _, _, fp in OBJECTS:
        if fp:
            rect(x - fp[0], y - fp[1], x + fp[0], y + fp[1], WALL)
    with open(os.path.join(out, "map.pgm"), "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (WIDTH, HEIGHT))
        f.write(bytes(px))
    with open(os.path.join(out, "map.yaml"), "w") as f:
        f.write("# Test world `%s` (written by ../%s; do not edit by hand).\n" % (name, script) +
                "image: map.pgm\nresolution: %s\norigin: [%.1f, %.1f, 0.0]\nnegate: 0\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n" % (RES, ORIGIN[0], ORIGIN[1]))

    def q(s):
        return '"' + s.replace('"', '\\"') + '"'

    with open(os.path.join(out, "places.yaml"), "w") as f:
        f.write("# Destinations in the schema of the official sil_config.yaml (written by ../%s).\n"
                "destinations:\n" % script)
        key, disp, al, typ, (x, y), rad = HALL
        places = [(key, disp, al, typ, (x, y), rad)] + [(r[0], r[1], r[2], r[3], r[8], r[9]) for r in ROOMS]
        for key, disp, al, typ, (x, y), rad in places:
            f.write("  %s:\n    display_name: %s\n    aliases: [%s]\n    coords: {x: %s, y: %s, z: 0.0}\n"
                    "    type: %s\n    radius: %s\n" % (key, q(disp), ", ".join(q(a) for a in al), x, y, typ, rad))
    with open(os.path.join(out, "objects.yaml"), "w") as f:
        f.write("# Ground truth for perception and scoring (written by ../%s).\nobjects:\n" % script)
        for cls, x, y, z, place, _ in OBJECTS:
            f.write("  - {class: %s, x: %s, y: %s, z: %s, place: %s}\n" % (q(cls) if " " in cls else cls, x, y, z, place))
    with open(os.path.join(out, "robot.yaml"), "w") as f:
        f.write("# The simulated robot of the %s world (written by ../%s).\n" % (name, script) +
                "radius: 0.3\nmax_linear_speed: 1.2\ndefault_linear_speed: 0.6\nmax_angular_speed: 1.2\n"
                "start: {x: 0.0, y: 0.0, yaw: 0.0}\n"
                "camera: {hfov_deg: 69.4, range_m: 6.0, width: 640, height: 480, mount_height_m: 1.0}\n")


if __name__ == "__main__":
    main()
