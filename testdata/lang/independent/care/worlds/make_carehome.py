#!/usr/bin/env python3
"""Writes worlds/carehome/: Willow Court care home, ground floor (one ward).

Standard library only. Frame: metres, origin at the map's lower-left corner.
Layout (50 m x 22 m):
  x 0-10      garden (fenced by the outer wall)
  y 11-14     main corridor, x 10-50
  north row   reception, visitors' toilet, rooms 101-103, assisted bathroom,
              rooms 104-105, quiet lounge, chapel
  south row   day room, dining hall, pharmacy, nurses' station, shower room,
              physiotherapy gym, laundry, lift A, lift B (plant room behind)
"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "carehome")
RES = 0.05
W_M, H_M = 50.0, 22.0
W, H = int(round(W_M / RES)), int(round(H_M / RES))
FREE, WALL = 254, 0
T = 0.2  # wall thickness

grid = [[FREE] * W for _ in range(H)]


def px(v):
    return int(round(v / RES))


def fill(x0, y0, x1, y1, val):
    """Fill the rectangle [x0,x1] x [y0,y1] (metres)."""
    c0, c1 = max(0, px(min(x0, x1))), min(W, px(max(x0, x1)))
    r_lo, r_hi = max(0, px(min(y0, y1))), min(H, px(max(y0, y1)))
    for yy in range(r_lo, r_hi):
        row = H - 1 - yy
        for xx in range(c0, c1):
            grid[row][xx] = val


def hwall(y, x0, x1):
    fill(x0, y - T / 2, x1, y + T / 2, WALL)


def vwall(x, y0, y1):
    fill(x - T / 2, y0, x + T / 2, y1, WALL)


def hdoor(y, x0, x1):
    fill(x0, y - T, x1, y + T, FREE)


def vdoor(x, y0, y1):
    fill(x - T, y0, x + T, y1, FREE)


# outer walls
fill(0, 0, W_M, T, WALL)
fill(0, H_M - T, W_M, H_M, WALL)
fill(0, 0, T, H_M, WALL)
fill(W_M - T, 0, W_M, H_M, WALL)

# garden / building wall
vwall(10, 0, H_M)
vdoor(10, 4.0, 6.0)      # day room french doors to the garden
vdoor(10, 11.7, 13.3)    # garden door at the west end of the corridor

# corridor walls
hwall(11, 10, W_M)
hwall(14, 10, W_M)

# north row partitions and doors (door centre, width)
north = [16, 18.5, 22.5, 26.5, 30.5, 33.5, 37.5, 41.5, 46]
for x in north:
    vwall(x, 14, H_M)
north_doors = [(13.0, 3.0), (17.25, 1.0), (20.5, 1.0), (24.5, 1.0), (28.5, 1.0),
               (32.0, 1.2), (35.5, 1.0), (39.5, 1.0), (43.75, 1.6), (47.9, 1.4)]
for cx, w in north_doors:
    hdoor(14, cx - w / 2, cx + w / 2)

# south row partitions and doors
south = [20, 28, 31, 35, 37.5, 43, 46, 47.9]
for x in south:
    vwall(x, 0, 11)
# lifts: two cabs x 46-47.9 and 47.9-49.8, y 8.5-11; plant room below is solid
hwall(8.5, 46, W_M)
fill(46, 0, W_M, 8.5, WALL)
south_doors = [(15.0, 2.0), (24.0, 2.0), (29.5, 1.0), (33.0, 3.0), (36.25, 1.0),
               (40.25, 1.5), (44.5, 1.0), (46.95, 1.0), (48.85, 1.0)]
for cx, w in south_doors:
    hdoor(11, cx - w / 2, cx + w / 2)
vdoor(20, 5.0, 7.0)      # day room <-> dining hall

# furniture drawn into the map: beds along the back wall of each bedroom,
# the big bath in the assisted bathroom, the counter of the nurses' station
for bx in (20.5, 24.5, 28.5, 35.5, 39.5):
    fill(bx - 0.5, 19.6, bx + 0.5, 21.6, WALL)
fill(31.2, 19.8, 32.8, 21.6, WALL)
fill(32.5, 9.3, 34.3, 9.7, WALL)

os.makedirs(OUT, exist_ok=True)
with open(os.path.join(OUT, "map.pgm"), "wb") as f:
    f.write(b"P5\n# Willow Court care home\n%d %d\n255\n" % (W, H))
    f.write(bytes(v for row in grid for v in row))

with open(os.path.join(OUT, "map.yaml"), "w") as f:
    f.write("image: map.pgm\nresolution: %.2f\norigin: [0.0, 0.0, 0.0]\n"
            "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n" % RES)

PLACES = [
    # key, display, aliases, type, x, y, radius, description
    ("reception", "Reception", ["front desk", "main entrance", "front door", "entrance hall", "signing-in desk"],
     "reception", 13.0, 18.0, 2.5, "where visitors sign in by the front door"),
    ("visitors_toilet", "Visitors' Toilet", ["visitor toilet", "guest toilet", "public loo", "toilet by reception"],
     "bathroom", 17.25, 17.5, 0.9, "the small toilet next to reception for visitors"),
    ("room_101", "Room 101 (Edith Parker)", ["room one oh one", "Edith's room", "Mrs Parker's room", "Edie's room"],
     "bedroom", 20.5, 17.5, 1.8, "Edith Parker's bedroom"),
    ("room_102", "Room 102 (Harold Jenkins)", ["room one oh two", "Harold's room", "Mr Jenkins's room", "Harry's room"],
     "bedroom", 24.5, 17.5, 1.8, "Harold Jenkins's bedroom"),
    ("room_103", "Room 103 (Rose Okafor)", ["room one oh three", "Rose's room", "Mrs Okafor's room"],
     "bedroom", 28.5, 17.5, 1.8, "Rose Okafor's bedroom"),
    ("assisted_bathroom", "Assisted Bathroom", ["bathroom with the hoist", "big bathroom", "tub room"],
     "bathroom", 32.0, 17.0, 1.3, "the bathroom with the hoist and the big bath"),
    ("room_104", "Room 104 (Albert Nowak)", ["room one oh four", "Albert's room", "Mr Nowak's room", "Bert's room"],
     "bedroom", 35.5, 17.5, 1.8, "Albert Nowak's bedroom"),
    ("room_105", "Room 105 (Margaret Hughes)", ["room one oh five", "Peggy's room", "Margaret's room", "Mrs Hughes's room"],
     "bedroom", 39.5, 17.5, 1.8, "Margaret Hughes's bedroom"),
    ("quiet_lounge", "Quiet Lounge", ["little lounge", "reading room", "library corner"],
     "lounge", 43.75, 18.0, 2.0, "the small lounge with no television and the bookshelves"),
    ("chapel", "Chapel", ["prayer room", "multi-faith room"],
     "chapel", 47.9, 18.0, 1.6, "where the Sunday service is held"),
    ("corridor", "Main Corridor", ["hallway", "the hall", "main corridor"],
     "corridor", 30.0, 12.5, 3.0, "the long corridor that joins every room"),
    ("day_room", "Day Room", ["big lounge", "TV lounge", "sitting room", "lounge with the telly"],
     "lounge", 15.0, 6.0, 4.0, "the big lounge with the television and the armchairs"),
    ("dining_hall", "Dining Hall", ["dining room", "restaurant", "canteen"],
     "dining_room", 24.0, 6.0, 3.5, "where residents have their meals"),
    ("pharmacy", "Pharmacy", ["medication room", "meds room", "clinic room", "drug room"],
     "pharmacy", 29.5, 6.0, 1.3, "where the medicines are kept and made up"),
    ("nurses_station", "Nurses' Station", ["nurses station", "nursing station", "the station", "nurses' office"],
     "office", 33.0, 7.5, 1.8, "where the nurses keep the notes and do the handover"),
    ("shower_room", "Shower Room", ["wet room", "showers", "walk-in shower"],
     "bathroom", 36.25, 7.0, 1.0, "the walk-in shower"),
    ("physio_gym", "Physiotherapy Gym", ["physio", "physio room", "the gym", "rehab room"],
     "gym", 40.25, 6.0, 2.5, "with the parallel bars and the exercise bike"),
    ("laundry", "Laundry", ["laundry room", "linen room"],
     "laundry", 44.5, 6.0, 1.4, "where the sheets and clothes are washed"),
    ("lift_a", "Lift A", ["passenger lift", "small lift"],
     "lift", 46.95, 9.7, 0.8, "the small passenger lift"),
    ("lift_b", "Lift B", ["bed lift", "service lift", "big lift"],
     "lift", 48.85, 9.7, 0.8, "the big lift that takes beds and trolleys"),
    ("garden", "Garden", ["courtyard", "patio", "outside"],
     "garden", 5.0, 11.0, 4.5, "outside, with the benches and the bird table"),
]


def q(s):
    return '"' + s.replace('\\', '\\\\').replace('"', '\\"') + '"'


with open(os.path.join(OUT, "places.yaml"), "w") as f:
    f.write("destinations:\n")
    for key, disp, al, typ, x, y, r, desc in PLACES:
        f.write("  %s:\n" % key)
        f.write("    display_name: %s\n" % q(disp))
        f.write("    aliases: [%s]\n" % ", ".join(q(a) for a in al))
        f.write("    coords: {x: %.2f, y: %.2f, z: 0.0}\n" % (x, y))
        f.write("    type: %s\n" % typ)
        f.write("    radius: %.1f\n" % r)
        # this build's places.yaml accepts no `description` key: kept as a comment
        f.write("    # %s\n" % desc)

OBJECTS = [
    # class, x, y, z, place
    ("armchair", 13.0, 4.0, 0.45, "day_room"),
    ("armchair", 14.5, 3.5, 0.45, "day_room"),
    ("armchair", 16.0, 4.0, 0.45, "day_room"),
    ("television", 15.0, 1.0, 1.2, "day_room"),
    ("piano", 18.5, 8.5, 0.9, "day_room"),
    ("dining table", 22.5, 4.5, 0.75, "dining_hall"),
    ("dining table", 25.5, 4.5, 0.75, "dining_hall"),
    ("chair", 22.5, 5.5, 0.45, "dining_hall"),
    ("fridge", 30.3, 4.8, 0.9, "pharmacy"),
    ("medicine trolley", 29.0, 7.0, 0.5, "pharmacy"),
    ("computer", 33.0, 8.5, 1.0, "nurses_station"),
    ("vending machine", 15.2, 20.8, 0.9, "reception"),
    ("potted plant", 11.0, 20.5, 0.4, "reception"),
    ("wheelchair", 11.5, 16.0, 0.5, "reception"),
    ("wheelchair", 38.0, 12.0, 0.5, "corridor"),
    ("bed", 20.5, 20.6, 0.5, "room_101"),
    ("bed", 24.5, 20.6, 0.5, "room_102"),
    ("bed", 28.5, 20.6, 0.5, "room_103"),
    ("bed", 35.5, 20.6, 0.5, "room_104"),
    ("bed", 39.5, 20.6, 0.5, "room_105"),
    ("hoist", 32.6, 16.0, 1.2, "assisted_bathroom"),
    ("exercise bike", 41.5, 4.0, 0.6, "physio_gym"),
    ("parallel bars", 39.0, 4.0, 0.9, "physio_gym"),
    ("washing machine", 45.0, 5.0, 0.5, "laundry"),
    ("bookshelf", 45.2, 20.5, 1.0, "quiet_lounge"),
    ("lectern", 47.9, 20.0, 1.0, "chapel"),
    ("bench", 4.0, 12.5, 0.45, "garden"),
    ("bird table", 6.0, 9.5, 1.2, "garden"),
    ("potted plant", 7.0, 13.0, 0.4, "garden"),
]

with open(os.path.join(OUT, "objects.yaml"), "w") as f:
    f.write("objects:\n")
    for cls, x, y, z, pl in OBJECTS:
        f.write("  - {class: %s, x: %.2f, y: %.2f, z: %.2f, place: %s}\n" % (q(cls), x, y, z, pl))

with open(os.path.join(OUT, "robot.yaml"), "w") as f:
    f.write("radius: 0.25\nmax_linear_speed: 0.8\ndefault_linear_speed: 0.4\n"
            "max_angular_speed: 1.0\nstart: {x: 12.5, y: 17.0, yaw: 0.0}\n")

# sanity: every place and object on a free cell
def at(x, y):
    return grid[H - 1 - px(y)][px(x)]

for key, disp, al, typ, x, y, r, desc in PLACES:
    assert at(x, y) == FREE, key
for cls, x, y, z, pl in OBJECTS:
    if at(x, y) != FREE and cls != "bed":
        raise SystemExit("object %s at %.2f,%.2f on a wall" % (cls, x, y))
print("wrote", OUT, "(%dx%d px, %d places, %d objects)" % (W, H, len(PLACES), len(OBJECTS)))
