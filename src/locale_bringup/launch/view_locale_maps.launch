<launch>
  <!-- Look at saved locale maps in rviz: published where the live mapper publishes its grids. -->
  <arg name="directory" default="$(env HOME)/.ros/locale_maps"/>
  <arg name="name" default="demo_room"/>
  <arg name="rviz" default="true"/>

  <node pkg="locale_mapping" type="locale_map_publisher" name="himm_mapper" output="screen">
    <param name="directory" value="$(arg directory)"/>
    <param name="name" value="$(arg name)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find locale_bringup)/rviz/himm_grids.rviz"/>
</launch>
