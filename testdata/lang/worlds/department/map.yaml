# Test world `department` (written by ../make_department.py; do not edit by hand).
image: map.pgm
resolution: 0.05
origin: [-2.0, -12.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
