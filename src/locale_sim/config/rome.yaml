# The simulated ROME: a Labmate base with a ring of 24 sonars, 8 IR detectors, 4 bumpers and
# three cameras (two side-looking, one forward). Units: metres, seconds, degrees where _deg.
name: rome
base: {radius: 0.3, wheel_base: 0.5, max_speed: 0.6, max_turn_rate: 1.2, max_accel: 0.6, max_turn_accel: 2.0}
odometry:
  encoder_noise: 0.01       # sigma per wheel, fraction of the distance
  slip_probability: 0.002   # per 10 ms step and wheel
  slip_fraction: 0.2
  left_scale_error: 0.001   # systematic wheel radius errors the odometry does not know about
  right_scale_error: -0.001
  wheel_base_error: 0.01
sonar:
  count: 24
  ring_radius: 0.3
  height: 0.9               # tables (0.75 m) pass under the beams
  cone_deg: 30
  cone_rays: 9
  min_range: 0.15
  max_range: 10.0
  noise_base: 0.01
  noise_per_metre: 0.01
  dropout: 0.005
  multipath_probability: 0.5
  firing_groups: 4          # 6 transducers 60 deg apart fire together
  group_period: 0.05        # the whole ring every 0.2 s
infrared:
  count: 8
  ring_radius: 0.3
  height: 0.25
  min_range: 0.1
  max_range: 0.8
  period: 0.1
  false_detection: 0.002
  missed_detection: 0.01
bumpers:
  height: 0.1
  contact_distance: 0.02
  period: 0.1
  list:
    - {name: front, angle_deg: 0, arc_deg: 90}
    - {name: left, angle_deg: 90, arc_deg: 90}
    - {name: back, angle_deg: 180, arc_deg: 90}
    - {name: right, angle_deg: -90, arc_deg: 90}
cameras:
  width: 256
  height: 32
  fov_deg: 55
  mount_height: 1.0
  period: 0.1
  brightness_noise: 0.02
  flicker: 0.01
  list:
    - {name: left, x: 0.0, y: 0.2, yaw_deg: 90}
    - {name: right, x: 0.0, y: -0.2, yaw_deg: -90}
    - {name: front, x: 0.25, y: 0.0, yaw_deg: 0}
