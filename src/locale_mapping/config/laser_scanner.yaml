# HIMM mapper configuration for a robot with one planar laser scanner on `scan` (sensor_msgs/LaserScan):
# every beam a narrow range reading, inserted with the sonar's HIMM rule (the thesis's features and
# classifiers take the laser map in the sonar map's place). For bag_to_maps --config and the live mapper.
locale_frame: odom
grid_width: 100          # cells
grid_height: 100         # cells
resolution: 0.2          # m
origin_x: -10.0          # m, outer corner of cell (0, 0) in the locale frame
origin_y: -10.0          # m
hit_increment: 3
miss_decrement: 1
max_reading_age: 1.0     # s
tf_wait: 0.5             # s

plugins:
  - {name: laser, type: locale_mapping::LaserPlugin}

laser:
  topics: [scan]
  beam_step: 1
