# The bag rostest: a laser scanner, every beam, with a range limit and a no-return rule, and a
# left-looking camera; the grids in odom.
locale_frame: odom
max_reading_age: 1.0
tf_wait: 0.5
update_rate: 50.0
publish_rate: 10.0
plugins:
  - {name: laser, type: locale_mapping::LaserPlugin}
  - {name: vision, type: locale_mapping::VisionPlugin}
laser:
  topics: [scan]
  range_limit: 3.0      # m: an echo beyond only clears, up to it
  no_return_clear: 1.0  # m: how far a beam with no return clears
vision:
  topics: [camera/left/image_raw]   # camera_info beside it
  odom_topic: odom
  debug_images: false
