# HIMM mapper configuration for a ROME-like robot: a ring of 24 sonars, 8 IR detectors, 4 bumpers.
# Topic names are relative to the mapper's namespace.
locale_frame: odom
grid_width: 100          # cells
grid_height: 100         # cells
resolution: 0.2          # m
origin_x: -10.0          # m, outer corner of cell (0, 0) in the locale frame
origin_y: -10.0          # m
hit_increment: 3
miss_decrement: 1
growth_rate_operator: false
update_rate: 20.0        # Hz
publish_rate: 2.0        # Hz
max_reading_age: 1.0     # s
tf_wait: 0.5             # s

plugins:
  - {name: sonar, type: locale_mapping::SonarPlugin}
  - {name: infrared, type: locale_mapping::InfraredPlugin}
  - {name: bumper, type: locale_mapping::BumperPlugin}
  - {name: vision, type: locale_mapping::VisionPlugin}

sonar:
  topics: [sonar/0, sonar/1, sonar/2, sonar/3, sonar/4, sonar/5, sonar/6, sonar/7,
           sonar/8, sonar/9, sonar/10, sonar/11, sonar/12, sonar/13, sonar/14, sonar/15,
           sonar/16, sonar/17, sonar/18, sonar/19, sonar/20, sonar/21, sonar/22, sonar/23]
infrared:
  topics: [ir/0, ir/1, ir/2, ir/3, ir/4, ir/5, ir/6, ir/7]
  line_length: 0.0       # m; 0: each reading's max_range
  detection_increment: 1
  no_detection_decrement: 1
bumper:
  topics: [bumper/front, bumper/left, bumper/back, bumper/right]
  contact_increment: 3
vision:
  topics: [camera/left/image_raw, camera/right/image_raw]   # camera_info beside each
  odom_topic: odom
  base_frame: base_link
  max_depth: 6.0           # m
  debug_images: true       # ~vision/<camera>/epi and ~vision/<camera>/traces
