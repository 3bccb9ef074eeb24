<launch>
  <!-- make demo-mapping: the simulated ROME explores a room of the default world, the HIMM mapper maps it,
       and mapping_summary saves the maps and prints a summary. -->
  <arg name="out_dir" default="$(env HOME)/.ros/locale_maps"/>
  <arg name="locale" default="room_eb330"/>
  <arg name="run" default="0"/>
  <arg name="seed" default="1"/>
  <arg name="rate_factor" default="10.0"/>
  <arg name="rviz" default="false"/>

  <param name="/use_sim_time" value="true"/>
  <node pkg="locale_sim_ros" type="rome_simulator" name="rome_simulator" output="screen">
    <param name="world" value="$(find locale_bringup)/maps/eb_floor3.world.yaml"/>
    <param name="robot_description" value="$(find locale_sim)/config/rome.yaml"/>
    <param name="explore_locale" value="$(arg locale)"/>
    <param name="explore_run" value="$(arg run)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="rate_factor" value="$(arg rate_factor)"/>
  </node>
  <include file="$(find locale_mapping)/launch/himm_mapper.launch">
    <arg name="save_directory" value="$(arg out_dir)"/>
    <arg name="locale_frame" value="locale_map"/>
  </include>
  <!-- The room grid of the dataset: the locale frame's origin at the doorway, 18 m into the room. -->
  <param name="/himm_mapper/origin_y" value="-2.0"/>

  <!-- Ends the launch when it has saved the maps and printed its summary. -->
  <node pkg="locale_mapping" type="mapping_summary.py" name="mapping_summary" output="screen" required="true">
    <param name="map_name" value="demo_$(arg locale)"/>
    <param name="summary_file" value="$(arg out_dir)/demo_summary.txt"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find locale_bringup)/rviz/rome_sim.rviz"/>
</launch>
