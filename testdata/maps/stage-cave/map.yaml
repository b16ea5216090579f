# Player/Stage's "cave" floor plan, as Stage and stage_ros draw it: 16 × 16 m
# from a 500 × 500 image (0.032 m per pixel), centred on the origin.
image: cave.png
resolution: 0.032
origin: [-8.0, -8.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
