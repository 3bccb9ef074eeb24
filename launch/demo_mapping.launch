<launch>
  <!-- make demo: the HIMM mapper maps one generated room in simulated time and saves its maps. -->
  <arg name="out_dir" default="$(dirname)/../out"/>
  <arg name="rviz" default="false"/>
  <arg name="rate_factor" default="10.0"/>

  <param name="/use_sim_time" value="true"/>

  <include file="$(find locale_mapping)/launch/himm_mapper.launch">
    <arg name="save_directory" value="$(arg out_dir)"/>
  </include>

  <!-- Ends the launch when it has saved the maps and printed its summary. -->
  <node pkg="locale_mapping" type="demo_room_player.py" name="demo_room_player" output="screen" required="true">
    <param name="rate_factor" value="$(arg rate_factor)"/>
    <param name="map_name" value="demo_room"/>
    <param name="summary_file" value="$(arg out_dir)/demo_summary.txt"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/../rviz/himm_grids.rviz"/>
</launch>
