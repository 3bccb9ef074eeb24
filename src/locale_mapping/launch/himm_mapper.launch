<launch>
  <!-- The HIMM mapper alone, with its parameters. -->
  <arg name="config" default="$(find locale_mapping)/config/rome_sensors.yaml"/>
  <arg name="save_directory" default="$(env HOME)/.ros/locale_maps"/>
  <arg name="locale_frame" default="odom"/>

  <node pkg="locale_mapping" type="himm_mapper" name="himm_mapper" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="save_directory" value="$(arg save_directory)"/>
    <param name="locale_frame" value="$(arg locale_frame)"/>
  </node>
</launch>
