<launch>
  <!-- Coarse-level localization and delivery on a real robot: the same nodes as localization_sim.launch
       without the simulator. The robot's driver publishes odom -> base_link, the sensor frames and sensor_msgs/Range
       topics: name them below (for the mapper and the planner alike). The building frame is
       whatever frame the database's locale frames were recorded in (default map: another localizer, or a
       static transform, must provide map -> odom; this stack never publishes it). -->
  <arg name="database"/>
  <arg name="building_frame" default="map"/>
  <arg name="odom_frame" default="odom"/>
  <arg name="base_frame" default="base_link"/>
  <!-- Where the mapper saves locale maps: outside the source tree, which an installed stack does not have. -->
  <arg name="out_dir" default="$(env HOME)/.ros/locale_maps"/>
  <arg name="mapper_config" default="$(find locale_mapping)/config/rome_sensors.yaml"/>
  <arg name="rviz" default="false"/>
  <!-- rviz's fixed frame: the building frame, or odom on a robot with nothing publishing map -> odom. -->
  <arg name="rviz_fixed_frame" default="$(arg building_frame)"/>
  <!-- The delivery planner: odometry, a ring of range sensors, IR detectors and bumpers in, cmd_vel out. -->
  <arg name="planner" default="true"/>
  <!-- The robot's topic and mount-frame names (patterns: {k} the transducer's index, {name} a bumper's): the
       planner's, and the mapper's in place of mapper_config's (its plugins' topics renamed, the vision
       plugin's odom_topic), so that both hear the same robot. -->
  <arg name="odom_topic" default="odom"/>
  <arg name="cmd_vel_topic" default="cmd_vel"/>
  <arg name="sonar_topic" default="sonar/{k}"/>
  <arg name="ir_topic" default="ir/{k}"/>
  <arg name="bumper_topic" default="bumper/{name}"/>
  <arg name="sonar_frame" default="sonar_{k}"/>
  <arg name="ir_frame" default="ir_{k}"/>
  <!-- The mapper's laser and cameras (empty: as mapper_config lists them); camera_topics a YAML list,
       e.g. "[cam_left/image_raw, cam_right/image_raw]". -->
  <arg name="laser_topic" default=""/>
  <arg name="camera_topics" default=""/>
  <!-- The locale teacher (locale_teach): teach the building live, `teach start door` ... `teach done ID`. -->
  <arg name="teach" default="false"/>
  <!-- The coarse pose on locale_localizer/pose, e.g. to relocalise amcl (remap it to amcl's initialpose). -->
  <arg name="publish_pose" default="false"/>
  <!-- No map nearer than this to a training pattern is rejected as unknown (0: the learned rule alone). -->
  <arg name="min_rejection_distance" default="0.0"/>
  <!-- m into a room its grid is centred when the teacher and the planner map it: 8 (a grid reaching 18 m
       in, the thesis's layout and the simulated ROME's) or 0 for a robot with a long-range laser (the grid
       centred on the doorway holds the view across the corridor, where look-alike rooms differ). Teach and
       deliver with the same value. -->
  <arg name="room_grid_shift" default="8.0"/>
  <!-- The frame the grids are fixed in while a locale is mapped (see locale_mapping's README): the
       planner's and the teacher's mapping frame when either runs, else odom (mapping by hand). -->
  <arg name="locale_frame" default="$(eval 'delivery_locale' if planner or teach else 'odom')"/>

  <include file="$(find locale_mapping)/launch/himm_mapper.launch">
    <arg name="save_directory" value="$(arg out_dir)"/>
    <arg name="config" value="$(arg mapper_config)"/>
    <arg name="locale_frame" value="$(arg locale_frame)"/>
    <arg name="sonar_topic" value="$(arg sonar_topic)"/>
    <arg name="ir_topic" value="$(arg ir_topic)"/>
    <arg name="bumper_topic" value="$(arg bumper_topic)"/>
    <arg name="laser_topic" value="$(arg laser_topic)"/>
    <arg name="camera_topics" value="$(arg camera_topics)"/>
    <arg name="odom_topic" value="$(arg odom_topic)"/>
  </include>
  <include file="$(find locale_bringup)/launch/localization_nodes.launch">
    <arg name="database" value="$(arg database)"/>
    <arg name="building_frame" value="$(arg building_frame)"/>
    <arg name="odom_frame" value="$(arg odom_frame)"/>
    <arg name="base_frame" value="$(arg base_frame)"/>
    <arg name="planner" value="$(arg planner)"/>
    <arg name="publish_pose" value="$(arg publish_pose)"/>
    <arg name="min_rejection_distance" value="$(arg min_rejection_distance)"/>
    <arg name="room_grid_shift" value="$(arg room_grid_shift)"/>
    <arg name="odom_topic" value="$(arg odom_topic)"/>
    <arg name="cmd_vel_topic" value="$(arg cmd_vel_topic)"/>
    <arg name="sonar_topic" value="$(arg sonar_topic)"/>
    <arg name="ir_topic" value="$(arg ir_topic)"/>
    <arg name="bumper_topic" value="$(arg bumper_topic)"/>
    <arg name="sonar_frame" value="$(arg sonar_frame)"/>
    <arg name="ir_frame" value="$(arg ir_frame)"/>
  </include>
  <node if="$(arg teach)" pkg="locale_teach" type="locale_teacher" name="locale_teacher" output="screen">
    <param name="building_frame" value="$(arg building_frame)"/>
    <param name="odom_frame" value="$(arg odom_frame)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
    <param name="room_grid_shift" value="$(arg room_grid_shift)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find locale_bringup)/rviz/localization.rviz -f $(arg rviz_fixed_frame)"/>
</launch>
