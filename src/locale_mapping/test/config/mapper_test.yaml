# A small robot for the mapper rostests: two sonars, one IR detector, one bumper.
locale_frame: odom
max_reading_age: 1.0
tf_wait: 0.5
update_rate: 50.0
publish_rate: 10.0
plugins:
  - {name: sonar, type: locale_mapping::SonarPlugin}
  - {name: infrared, type: locale_mapping::InfraredPlugin}
  - {name: bumper, type: locale_mapping::BumperPlugin}
sonar:
  topics: [sonar/0, sonar/1]
infrared:
  topics: [ir/0]
bumper:
  topics: [bumper/front]
