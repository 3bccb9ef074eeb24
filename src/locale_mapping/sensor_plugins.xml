<library path="lib/liblocale_mapping_plugins">
  <class type="locale_mapping::SonarPlugin" base_class_type="locale_mapping::SensorPlugin">
    <description>
      A sonar ring: subscribes to a list of sensor_msgs/Range (ULTRASOUND) topics and applies the
      HIMM rule to one grid: +3 at the sensed distance on the acoustic axis, -1 on each cell before it;
      a reading at maximum range (or +Inf) only clears.
    </description>
  </class>
  <class type="locale_mapping::InfraredPlugin" base_class_type="locale_mapping::SensorPlugin">
    <description>
      IR proximity detectors: sensor_msgs/Range (INFRARED) topics, binary per REP-117. A detection
      increments the cells of a short line in front of the detector, no detection decrements them.
    </description>
  </class>
  <class type="locale_mapping::BumperPlugin" base_class_type="locale_mapping::SensorPlugin">
    <description>
      Bumpers or tactile sensors: locale_msgs/BumperState topics. A contact increments the cell at
      the bumper frame's origin (the contact point).
    </description>
  </class>
  <class type="locale_mapping::VisionPlugin" base_class_type="locale_mapping::SensorPlugin">
    <description>
      Lateral-motion vision: side-looking cameras (sensor_msgs/Image with CameraInfo) and odometry.
      Middle scanlines are averaged into rows of an epipolar-plane image; Prewitt edges are traced
      and fitted; each located edge gets +3 and the cells on its line of sight from the optical
      centre -1, in one vision grid for all cameras.
    </description>
  </class>
  <class type="locale_mapping::LaserPlugin" base_class_type="locale_mapping::SensorPlugin">
    <description>
      Laser scanners as range sensors: sensor_msgs/LaserScan topics. Every beam_step-th beam is one
      narrow range reading along its own axis, with the sonar's HIMM rule (+3 at the sensed distance,
      -1 on each cell before it), so laser-only logs build sonar-like maps.
    </description>
  </class>
</library>
