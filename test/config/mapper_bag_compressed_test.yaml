# The bag rostest's camera, its images recorded compressed (image_transport's <topic>/compressed).
locale_frame: odom
max_reading_age: 1.0
tf_wait: 0.5
update_rate: 50.0
publish_rate: 10.0
plugins:
  - {name: vision, type: locale_mapping::VisionPlugin}
vision:
  topics: [camera/left/image_raw]   # camera_info beside it
  image_transport: compressed
  odom_topic: odom
  debug_images: false
