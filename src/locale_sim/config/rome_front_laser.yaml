# The simulated ROME (rome.yaml's defaults for every part not given here) with a front planar laser as the
# robots of real logs carry it: a SICK-like scanner 0.25 m ahead of the centre, 0.3 m above the floor,
# 181 beams over 180 degrees, 5 scans a second, up to 30 m, a beam with no return written as max_range
# (as CARMEN logs do). It sees through the world's windows. Units: metres, seconds, degrees where _deg.
name: rome_front_laser
laser:
  beams: 181
  fov_deg: 180
  x: 0.25
  y: 0.0
  yaw_deg: 0
  height: 0.3
  min_range: 0.05
  max_range: 30.0
  noise: 0.01
  dropout: 0.002
  no_return: max_range
  period: 0.2
  sees_through_windows: true
