image: fixture_room_bumper.pgm
resolution: 0.2
origin: [-10, -10, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: raw
