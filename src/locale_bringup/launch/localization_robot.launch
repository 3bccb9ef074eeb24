<launch>
  <!-- Coarse-level localization and delivery on a real robot: the same nodes as localization_sim.launch
       without the simulator. The robot's driver publishes odom -> base_link, the sensor frames and sensor_msgs/Range
       topics; remap them here (or in the mapper's config) to the mapper's names. The building frame is
       whatever frame the database's locale frames were recorded in (default map: another localizer, or a
       static transform, must provide map -> odom; this stack never publishes it). -->
  <arg name="database"/>
  <arg name="building_frame" default="map"/>
  <!-- Where the mapper saves locale maps: outside the source tree, which an installed stack does not have. -->
  <arg name="out_dir" default="$(env HOME)/.ros/locale_maps"/>
  <arg name="mapper_config" default="$(find locale_mapping)/config/rome_sensors.yaml"/>
  <arg name="rviz" default="false"/>
  <!-- rviz's fixed frame: the building frame, or odom on a robot with nothing publishing map -> odom. -->
  <arg name="rviz_fixed_frame" default="$(arg building_frame)"/>
  <!-- The delivery planner (needs odom, sonar/k, ir/k, bumper/<name> as the simulator names them: remap). -->
  <arg name="planner" default="true"/>
  <!-- The coarse pose on locale_localizer/pose, e.g. to relocalise amcl (remap it to amcl's initialpose). -->
  <arg name="publish_pose" default="false"/>
  <!-- The frame the grids are fixed in while a locale is mapped (see locale_mapping's README): the
       planner's mapping frame when it runs, else odom (mapping by hand). -->
  <arg name="locale_frame" default="$(eval 'delivery_locale' if planner else 'odom')"/>

  <include file="$(find locale_mapping)/launch/himm_mapper.launch">
    <arg name="save_directory" value="$(arg out_dir)"/>
    <arg name="config" value="$(arg mapper_config)"/>
    <arg name="locale_frame" value="$(arg locale_frame)"/>
  </include>
  <include file="$(find locale_bringup)/launch/localization_nodes.launch">
    <arg name="database" value="$(arg database)"/>
    <arg name="building_frame" value="$(arg building_frame)"/>
    <arg name="planner" value="$(arg planner)"/>
    <arg name="publish_pose" value="$(arg publish_pose)"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find locale_bringup)/rviz/localization.rviz -f $(arg rviz_fixed_frame)"/>
</launch>
