# One side-looking camera for the vision rostest.
locale_frame: odom
max_reading_age: 2.0
tf_wait: 0.5
update_rate: 50.0
publish_rate: 10.0
plugins:
  - {name: vision, type: locale_mapping::VisionPlugin}
vision:
  topics: [camera/left/image_raw]
  odom_topic: odom
  window_rows: 10
  min_trace_rows: 6
