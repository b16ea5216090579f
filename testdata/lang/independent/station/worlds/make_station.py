#!/usr/bin/env python3
"""Write the 'station' world: a combined railway / bus station.

Layout (metres, map frame, origin at the lower-left corner of the image):
  y 1.0-4.7    forecourt outside: bike parking (west), bus bays, taxi rank (east)
  y 5.0-11.7   south row of rooms opening north onto the concourse:
               waiting room, ticket office, left luggage, lost property,
               west toilets, cafe, entrance hall (main doors to the forecourt),
               newsagent, first aid, security office, east toilets, workshop
  y 12.0-21.7  the concourse; lifts at the west end, escalators at the east end
  y 22.3-57.0  platforms 1, 2, 3, 4 (sections 4a north / 4b south), 5, 6,
               running north, with the tracks between them (not drivable);
               platform 1 has its own toilets at its north end
"""
import os

RES = 0.1
W_M, H_M = 90.0, 60.0
W, H = int(W_M / RES), int(H_M / RES)
FREE, WALL = 254, 0

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "station")

grid = [[WALL] * W for _ in range(H)]


def carve(x0, y0, x1, y1, value=FREE):
    """Set the cells whose centres lie in [x0,x1] x [y0,y1] (metres)."""
    c0, c1 = int(round(x0 / RES)), int(round(x1 / RES))
    r0, r1 = int(round(y0 / RES)), int(round(y1 / RES))
    for ry in range(max(r0, 0), min(r1, H)):
        row = grid[H - 1 - ry]          # image row 0 is the top (largest y)
        for cx in range(max(c0, 0), min(c1, W)):
            row[cx] = value


# --- free areas -------------------------------------------------------------
carve(1.0, 1.0, 89.0, 4.7)                 # forecourt
SOUTH_ROOMS = [                            # (x0, x1, door x0, door x1)
    (1.3, 9.8, 5.0, 7.0),                  # waiting room
    (10.1, 16.8, 12.5, 14.5),              # ticket office
    (17.1, 21.8, 18.8, 20.3),              # left luggage
    (22.1, 26.8, 23.8, 25.3),              # lost property
    (27.1, 30.8, 28.3, 29.7),              # west toilets
    (31.1, 37.8, 33.0, 36.0),              # cafe
    (38.1, 49.8, 38.1, 49.8),              # entrance hall, open to the concourse
    (50.1, 55.8, 52.0, 54.0),              # newsagent
    (56.1, 61.8, 58.0, 59.6),              # first aid
    (62.1, 67.8, 64.0, 65.6),              # security office
    (68.1, 71.8, 69.3, 70.7),              # east toilets
    (72.1, 88.7, 75.0, 77.5),              # workshop
]
for x0, x1, d0, d1 in SOUTH_ROOMS:
    carve(x0, 5.0, x1, 11.7)
    carve(d0, 11.6, d1, 12.1)              # door into the concourse
carve(41.0, 4.6, 47.0, 5.1)                # main doors to the forecourt
carve(84.0, 4.6, 86.0, 5.1)                # workshop back door (roller shutter)
carve(1.3, 12.0, 88.7, 21.7)               # concourse

PLATFORMS = [                              # (x0, x1, gate x0, gate x1)
    (10.0, 15.0, 11.0, 14.0),              # platform 1
    (20.0, 24.0, 20.8, 23.2),              # platform 2
    (30.0, 34.0, 30.8, 33.2),              # platform 3
    (40.0, 46.0, 41.5, 44.5),              # platform 4 (4b south, 4a north)
    (52.0, 56.0, 52.8, 55.2),              # platform 5
    (62.0, 66.0, 62.8, 65.2),              # platform 6
]
for x0, x1, g0, g1 in PLATFORMS:
    carve(x0, 22.3, x1, 57.0)
    carve(g0, 21.6, g1, 22.4)              # ticket gate line opening
# platform 1 toilets: a block at the north end of platform 1, door on its south wall
carve(10.0, 50.0, 15.0, 50.3, WALL)
carve(11.8, 49.9, 13.2, 50.4)
# a row of pillars down the concourse (obstacles, not walls across)
for px in (20.0, 30.0, 40.0, 50.0, 60.0, 70.0):
    carve(px - 0.3, 17.2, px + 0.3, 17.8, WALL)

os.makedirs(OUT, exist_ok=True)
with open(os.path.join(OUT, "map.pgm"), "wb") as f:
    f.write(b"P5\n# station world, 0.1 m per cell\n%d %d\n255\n" % (W, H))
    for row in grid:
        f.write(bytes(row))

with open(os.path.join(OUT, "map.yaml"), "w") as f:
    f.write("image: map.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\n"
            "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n")

# --- places -----------------------------------------------------------------
PLACES = [
    # key, display, aliases, type, x, y, radius, description
    ("concourse", "Main concourse", ["the concourse", "main hall", "the hall", "station hall"],
     "hall", 44.0, 17.0, 9.0, "the big hall between the entrance and the platforms"),
    ("information_desk", "Customer information desk", ["info desk", "information point", "help point", "customer service desk"],
     "desk", 60.0, 15.5, 1.5, "where staff answer passengers' questions"),
    ("main_entrance", "Main entrance", ["entrance hall", "front doors", "main doors", "way in"],
     "entrance", 44.0, 7.5, 3.5, "the doors out to the forecourt"),
    ("ticket_machines", "Ticket machines", ["ticket machine", "self-service tickets", "TVMs"],
     "service", 39.5, 9.0, 1.5, "self-service machines for buying tickets"),
    ("ticket_office", "Ticket office", ["booking office", "ticket counter", "tickets desk"],
     "office", 13.5, 8.5, 2.5, "staffed counter where tickets are sold"),
    ("left_luggage", "Left luggage", ["luggage storage", "baggage storage", "bag drop", "lockers"],
     "storage", 19.5, 8.5, 1.8, "where travellers leave bags for the day"),
    ("lost_property", "Lost property office", ["lost and found", "lost property"],
     "office", 24.5, 8.5, 1.8, "where items found on trains are kept"),
    ("toilets_west", "Toilets (west, by the cafe)", ["west toilets", "toilets by the cafe", "toilets next to the coffee shop"],
     "toilet", 29.0, 8.5, 1.5, "public toilets next to the cafe"),
    ("cafe", "Bean There cafe", ["coffee shop", "the coffee place", "Bean There", "buffet"],
     "cafe", 34.5, 8.5, 2.5, "sells coffee, tea and sandwiches"),
    ("newsagent", "Paper Trail newsagent", ["paper shop", "news kiosk", "Paper Trail", "magazine shop"],
     "shop", 53.0, 8.5, 2.0, "sells newspapers, magazines, snacks and drinks"),
    ("first_aid", "First aid room", ["medical room", "sick bay", "first aid"],
     "medical", 59.0, 8.5, 2.0, "room with a bed and a defibrillator for the injured"),
    ("security_office", "Security office", ["security", "control room", "CCTV room", "Control"],
     "office", 65.0, 8.5, 2.0, "where the security team watches the cameras"),
    ("toilets_east", "Toilets (east, by the workshop)", ["east toilets", "accessible toilets", "toilets by security"],
     "toilet", 70.0, 8.5, 1.5, "public and accessible toilets at the east end"),
    ("workshop", "Maintenance workshop", ["the shed", "maintenance", "engineering depot", "fitters' room"],
     "workshop", 80.0, 8.5, 4.0, "where the maintenance crew keep tools and spares"),
    ("waiting_room", "Waiting room", ["waiting area", "passenger lounge", "lounge"],
     "waiting_room", 5.5, 8.5, 3.0, "heated room with seats for people waiting"),
    ("lifts", "Lifts", ["lift", "elevator", "elevators"],
     "lift", 3.5, 17.0, 2.0, "lifts down to the subway, at the west end of the concourse"),
    ("escalators", "Escalators", ["escalator", "moving stairs"],
     "escalator", 86.0, 17.0, 2.0, "escalators down to the subway, at the east end of the concourse"),
    ("platform_1", "Platform 1", ["platform one"], "platform", 12.5, 35.0, 5.0, None),
    ("platform_1_toilets", "Platform 1 toilets", ["toilets on platform one", "platform toilets"],
     "toilet", 12.5, 53.0, 1.5, "small toilet block at the far end of platform 1"),
    ("platform_2", "Platform 2", ["platform two"], "platform", 22.0, 35.0, 5.0, None),
    ("platform_3", "Platform 3", ["platform three"], "platform", 32.0, 35.0, 5.0, None),
    ("platform_4a", "Platform 4a", ["platform four a", "4a"], "platform", 43.0, 46.0, 5.0,
     "the far, north end of platform 4"),
    ("platform_4b", "Platform 4b", ["platform four b", "4b"], "platform", 43.0, 30.0, 5.0,
     "the near, south end of platform 4, by the gates"),
    ("platform_5", "Platform 5", ["platform five"], "platform", 54.0, 35.0, 5.0, None),
    ("platform_6", "Platform 6", ["platform six"], "platform", 64.0, 35.0, 5.0, None),
    ("taxi_rank", "Taxi rank", ["taxis", "cab rank", "taxi stand"],
     "outdoor", 78.0, 2.8, 4.0, "where taxis wait outside, east of the main doors"),
    ("bike_parking", "Bike parking", ["bike racks", "cycle park", "bicycle parking"],
     "outdoor", 10.0, 2.8, 4.0, "bicycle racks outside, west of the main doors"),
    ("bus_bays", "Bus bays", ["bus station", "bus stops", "bus stands"],
     "outdoor", 58.0, 2.8, 5.0, "where the buses stop outside the station"),
]

def q(s):
    return '"' + s.replace('\\', '\\\\').replace('"', '\\"') + '"'

with open(os.path.join(OUT, "places.yaml"), "w") as f:
    f.write("destinations:\n")
    for key, disp, aliases, typ, x, y, r, desc in PLACES:
        f.write("  %s:\n" % key)
        f.write("    display_name: %s\n" % q(disp))
        f.write("    aliases: [%s]\n" % ", ".join(q(a) for a in aliases))
        f.write("    coords: {x: %.1f, y: %.1f, z: 0.0}\n" % (x, y))
        f.write("    type: %s\n" % typ)
        f.write("    radius: %.1f\n" % r)
        if desc:   # this sil build rejects `description` in places.yaml: kept as a comment
            f.write("    # %s\n" % desc)

OBJECTS = [
    # class, x, y, z, place, description
    ("departure_board", 44.0, 21.0, 2.5, "concourse", "big screen listing the departures"),
    ("departure_board", 44.0, 10.8, 2.5, "main_entrance", "small departures screen by the doors"),
    ("clock", 30.0, 21.2, 3.0, "concourse", None),
    ("bench", 25.0, 20.8, 0.45, "concourse", None),
    ("bench", 22.0, 40.0, 0.45, "platform_2", None),
    ("bench", 54.0, 32.0, 0.45, "platform_5", None),
    ("bench", 6.0, 10.5, 0.45, "waiting_room", None),
    ("bin", 50.5, 13.0, 0.5, "concourse", None),
    ("bin", 32.0, 30.0, 0.5, "platform_3", None),
    ("vending_machine", 18.0, 21.0, 0.9, "concourse", "snack and drink machine"),
    ("vending_machine", 64.5, 40.0, 0.9, "platform_6", "drinks machine"),
    ("ticket_machine", 39.0, 9.5, 0.8, "ticket_machines", None),
    ("ticket_machine", 39.0, 8.2, 0.8, "ticket_machines", None),
    ("defibrillator", 60.8, 10.8, 1.2, "first_aid", "green AED box on the wall"),
    ("wheelchair", 57.5, 7.0, 0.5, "first_aid", None),
    ("suitcase", 44.5, 28.0, 0.35, "platform_4b", "unattended blue suitcase"),
    ("umbrella", 25.5, 9.5, 0.5, "lost_property", None),
    ("luggage_trolley", 20.5, 7.0, 0.5, "left_luggage", None),
    ("coffee_machine", 36.5, 10.5, 1.0, "cafe", None),
    ("newspaper_rack", 54.5, 9.0, 0.8, "newsagent", None),
    ("cctv_monitor", 66.5, 10.5, 1.2, "security_office", None),
    ("toolbox", 81.0, 10.0, 0.9, "workshop", None),
    ("ladder", 85.0, 9.0, 1.0, "workshop", None),
    ("fire_extinguisher", 14.5, 24.0, 0.5, "platform_1", None),
    ("bicycle", 9.0, 3.0, 0.5, "bike_parking", None),
    ("car", 79.0, 2.5, 0.7, "taxi_rank", "a waiting taxi"),
]
with open(os.path.join(OUT, "objects.yaml"), "w") as f:
    f.write("objects:\n")
    for cls, x, y, z, place, desc in OBJECTS:
        # this sil build rejects `description` in objects.yaml: kept as a comment
        extra = "}   # %s" % desc if desc else "}"
        f.write("  - {class: %s, x: %.1f, y: %.1f, z: %.2f, place: %s%s\n"
                % (cls, x, y, z, place, extra))

with open(os.path.join(OUT, "robot.yaml"), "w") as f:
    f.write("radius: 0.3\nmax_linear_speed: 1.2\ndefault_linear_speed: 0.6\n"
            "max_angular_speed: 1.0\n"
            "start: {x: 44.0, y: 14.0, yaw: 1.5708}\n"
            "camera: {hfov_deg: 70, range_m: 8.0, fx: 457.0, fy: 457.0, cx: 320.0, cy: 240.0, width: 640, height: 480}\n")

# sanity: every place and object on a free cell
def free_at(x, y):
    return grid[H - 1 - int(y / RES)][int(x / RES)] == FREE
bad = [p[0] for p in PLACES if not free_at(p[4], p[5])]
bad += ["%s@%s" % (o[0], o[4]) for o in OBJECTS if not free_at(o[1], o[2])]
if bad:
    raise SystemExit("not on free cells: %s" % bad)
print("wrote %s: %d places, %d objects" % (OUT, len(PLACES), len(OBJECTS)))
