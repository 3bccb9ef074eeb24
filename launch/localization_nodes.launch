<launch>
  <!-- The localization nodes alone: the locale manager and the Bayes-weighted localizer. Included by
       localization_sim.launch and localization_robot.launch. -->
  <arg name="database"/>
  <arg name="building_frame" default="map"/>
  <arg name="mapper" default="himm_mapper"/>
  <arg name="odom_frame" default="odom"/>
  <arg name="base_frame" default="base_link"/>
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
  </node>
</launch>
