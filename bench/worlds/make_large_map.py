#!/usr/bin/env python3
"""Writes a large world for the loader's timing (bench/results/world.md): a
SIZE × SIZE map at 0.05 m (default 4000: 200 × 200 m), as a map_saver
would save it: a building of 10 m rooms on a grid, each with a doorway,
corridors between them, unknown space outside, and two places at far
corners. Usage: python3 make_large_map.py OUT_DIR [SIZE]
"""
import os
import sys


def main():
    out = sys.argv[1]
    size = int(sys.argv[2]) if len(sys.argv) > 2 else 4000
    res = 0.05
    free, wall, unknown = 254, 0, 205
    margin = 100  # cells of unknown space around the building
    room = 200  # 10 m rooms
    px = bytearray([unknown]) * (size * size)
    lo, hi = margin, size - margin
    for y in range(lo, hi):
        row = y * size
        px[row + lo:row + hi] = bytes([free]) * (hi - lo)
    for k in range(lo, hi + 1, room):
        k = min(k, hi - 1)
        for t in range(lo, hi):
            for w in range(4):  # 20 cm walls
                x = min(k + w, hi - 1)
                px[t * size + x] = wall  # vertical wall
                px[x * size + t] = wall  # horizontal wall
    # A 1.2 m doorway in every wall segment between two rooms.
    for k in range(lo + room, hi - 1, room):
        for a in range(lo, hi - room + 1, room):
            d = a + room // 2
            for t in range(d - 12, d + 12):
                for w in range(4):
                    px[t * size + k + w] = free
                    px[(k + w) * size + t] = free
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "map.pgm"), "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (size, size))
        f.write(bytes(px))
    with open(os.path.join(out, "map.yaml"), "w") as f:
        f.write("image: map.pgm\nresolution: %s\norigin: [0.0, 0.0, 0.0]\n"
                "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" % res)
    near = (lo + room // 2) * res
    far = (hi - room // 2) * res
    with open(os.path.join(out, "places.yaml"), "w") as f:
        f.write("destinations:\n"
                "  first_room:\n    coords: {x: %.2f, y: %.2f}\n"
                "  last_room:\n    coords: {x: %.2f, y: %.2f}\n" % (near, near, far, far))
    with open(os.path.join(out, "robot.yaml"), "w") as f:
        f.write("start: {x: %.2f, y: %.2f, yaw: 0.0}\n" % (near, near))


if __name__ == "__main__":
    main()
