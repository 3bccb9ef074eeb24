# The mapper rostest of the laser plugin: one scanner, every second beam.
locale_frame: odom
max_reading_age: 1.0
tf_wait: 0.5
update_rate: 50.0
publish_rate: 10.0
plugins:
  - {name: laser, type: locale_mapping::LaserPlugin}
laser:
  topics: [scan]
  beam_step: 2
