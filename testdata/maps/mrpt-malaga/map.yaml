# The University of Malaga campus as MRPT's SLAM mapped it in 2006 from a
# real robot's laser scans (Debian's mrpt-common, 2006-MalagaCampus.gridmap.gz),
# exported by make_map.py as MRPT's own grey image: 1888 × 2738 cells at 0.08 m.
image: malaga.png
resolution: 0.08
origin: [-10.0, -127.04, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
