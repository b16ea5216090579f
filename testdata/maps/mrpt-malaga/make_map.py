#!/usr/bin/env python3
"""Writes malaga.png, the occupancy grid that MRPT's SLAM built of the
University of Malaga campus (2006) from a real robot's laser scans, as the
grey image MRPT itself exports (COccupancyGridMap2D::saveAsBitmapFile):
each cell's probability of being free, f = 1 / (1 + exp(-l / 16)) for the
stored log-odds l (mrpt/maps/CLogOddsGridMapLUT.h), written as
trunc(255 f); the image's top row is the grid's highest y, as map_server
reads images.

The grid comes from Debian's package mrpt-common (BSD-3-clause):
    apt-get download mrpt-common && dpkg -x mrpt-common_*.deb x
    python3 make_map.py x/usr/share/mrpt/datasets/2006-MalagaCampus.gridmap.gz
It prints the map's resolution and origin for map.yaml.
"""
import gzip
import math
import struct
import sys
import zlib


def read_gridmap(path):
    """(width, height, x_min, y_min, resolution, cells) of an MRPT
    COccupancyGridMap2D archive (serialisation version 3, 8-bit cells)."""
    b = gzip.open(path).read()
    n = b[0] & 0x7F
    name, version = b[1 : 1 + n], b[1 + n]
    if name != b"COccupancyGridMap2D" or version != 3:
        sys.exit(f"not an MRPT occupancy grid of version 3: {name!r} v{version}")
    o = 2 + n
    bits = b[o]
    if bits != 8:
        sys.exit(f"{bits}-bit cells: only 8-bit grids are read")
    w, h = struct.unpack_from("<II", b, o + 1)
    x_min, _x_max, y_min, _y_max, res = struct.unpack_from("<5f", b, o + 9)
    start = o + 29
    cells = struct.unpack_from(f"<{w * h}b", b, start)
    return w, h, x_min, y_min, res, cells


def write_png(path, w, h, rows):
    """An 8-bit grey PNG of `rows` (top row first)."""
    raw = b"".join(b"\x00" + bytes(r) for r in rows)

    def chunk(kind, data):
        c = kind + data
        return struct.pack(">I", len(data)) + c + struct.pack(">I", zlib.crc32(c) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9))
    png += chunk(b"IEND", b"")
    open(path, "wb").write(png)


def main():
    w, h, x_min, y_min, res, cells = read_gridmap(sys.argv[1])
    grey = [int(255.0 * (1.0 / (1.0 + math.exp(-l / 16.0)))) for l in range(-128, 128)]
    rows = []
    for row_top in range(h):
        j = h - 1 - row_top
        rows.append([grey[cells[j * w + i] + 128] for i in range(w)])
    write_png("malaga.png", w, h, rows)
    print(f"{w} x {h} cells, resolution {res:.6g}, origin [{x_min:.6g}, {y_min:.6g}, 0.0]")


if __name__ == "__main__":
    main()
