<launch>
  <!-- The locale manager on a locale database file. -->
  <arg name="database"/>  <!-- the built-in building: maps/eb_floor3.locales.yaml -->
  <arg name="frame_id" default="map"/>
  <node pkg="locale_manager" type="locale_manager" name="locale_manager" output="screen">
    <param name="database" value="$(arg database)"/>
    <param name="frame_id" value="$(arg frame_id)"/>
  </node>
</launch>
