<launch>
  <!-- The localization nodes alone: the locale manager, the Bayes-weighted localizer and (planner:=true)
       the delivery planner. Included by localization_sim.launch and localization_robot.launch. With the
       planner, the mapper must map in the planner's mapping frame (delivery_locale) and the localizer
       recognises when the planner asks (with the type hint), not whenever the Scan goes off. -->
  <arg name="database"/>
  <arg name="building_frame" default="map"/>
  <arg name="mapper" default="himm_mapper"/>
  <arg name="odom_frame" default="odom"/>
  <arg name="base_frame" default="base_link"/>
  <arg name="planner" default="false"/>
  <!-- The localizer's coarse pose on locale_localizer/pose (for a metric localizer to start from). -->
  <arg name="publish_pose" default="false"/>
  <!-- No map nearer than this to a training pattern is rejected as unknown (0: the rule learned from the
       training maps alone); a building taught with a few visits of each locale needs one (README). -->
  <arg name="min_rejection_distance" default="0.0"/>
  <!-- m into the room the planner's room maps are centred (the database's layout: 8 the thesis's, a grid
       reaching 18 m in; 0 centred on the doorway, as a laser robot's rooms are best taught). -->
  <arg name="room_grid_shift" default="8.0"/>
  <!-- The planner's inputs and output: the robot's names (patterns with the transducer's {k}, a bumper's {name}). -->
  <arg name="odom_topic" default="odom"/>
  <arg name="cmd_vel_topic" default="cmd_vel"/>
  <arg name="sonar_topic" default="sonar/{k}"/>
  <arg name="ir_topic" default="ir/{k}"/>
  <arg name="bumper_topic" default="bumper/{name}"/>
  <arg name="sonar_frame" default="sonar_{k}"/>
  <arg name="ir_frame" default="ir_{k}"/>
  <include file="$(find locale_manager)/launch/locale_manager.launch">
    <arg name="database" value="$(arg database)"/>
    <arg name="frame_id" value="$(arg building_frame)"/>
  </include>
  <node pkg="locale_localization" type="locale_localizer" name="locale_localizer" output="screen">
    <param name="database" value="$(arg database)"/>
    <param name="frame_id" value="$(arg building_frame)"/>
    <param name="odom_frame" value="$(arg odom_frame)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
    <param name="mapper" value="$(arg mapper)"/>
    <param name="recognise_when_mapped" value="$(eval not planner)"/>
    <param name="publish_pose" value="$(arg publish_pose)"/>
    <param name="min_rejection_distance" value="$(arg min_rejection_distance)"/>
  </node>
  <node if="$(arg planner)" pkg="locale_delivery" type="delivery_planner" name="delivery_planner" output="screen">
    <param name="mapper" value="$(arg mapper)"/>
    <param name="odom_frame" value="$(arg odom_frame)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
    <param name="odom_topic" value="$(arg odom_topic)"/>
    <param name="sonar_topic" value="$(arg sonar_topic)"/>
    <param name="ir_topic" value="$(arg ir_topic)"/>
    <param name="bumper_topic" value="$(arg bumper_topic)"/>
    <param name="sonar_frame" value="$(arg sonar_frame)"/>
    <param name="ir_frame" value="$(arg ir_frame)"/>
    <param name="room_grid_shift" value="$(arg room_grid_shift)"/>
    <remap from="cmd_vel" to="$(arg cmd_vel_topic)"/>
  </node>
</launch>
