<launch>
  <!-- make bench: the simulator node as fast as it goes, every sensor on, the mapper listening. -->
  <include file="$(find locale_sim_ros)/launch/rome_simulator.launch">
    <arg name="world" value="$(find locale_bringup)/maps/eb_floor3.world.yaml"/>
    <arg name="rate_factor" value="0.0"/>
    <arg name="start_locale" value="door_d330"/>
  </include>
  <include file="$(find locale_mapping)/launch/himm_mapper.launch">
    <arg name="save_directory" value="$(optenv TMPDIR /tmp)/bench_sim"/>
  </include>
</launch>
