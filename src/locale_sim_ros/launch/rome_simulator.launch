<launch>
  <!-- The simulated ROME in a world, in simulated time (it publishes /clock). -->
  <arg name="world"/>  <!-- the built-in building: $(find locale_bringup)/maps/eb_floor3.world.yaml -->
  <arg name="robot_description" default="$(find locale_sim)/config/rome.yaml"/>
  <arg name="start_locale" default="door_d330"/>  <!-- "": start at start_x, start_y, start_yaw -->
  <arg name="start_x" default="0.0"/>
  <arg name="start_y" default="0.0"/>
  <arg name="start_yaw" default="0.0"/>
  <arg name="seed" default="1"/>
  <arg name="rate_factor" default="1.0"/>
  <arg name="cameras" default="true"/>

  <param name="/use_sim_time" value="true"/>
  <node pkg="locale_sim_ros" type="rome_simulator" name="rome_simulator" output="screen">
    <param name="world" value="$(arg world)"/>
    <param name="robot_description" value="$(arg robot_description)"/>
    <param name="start_locale" value="$(arg start_locale)"/>
    <param name="start_x" value="$(arg start_x)"/>
    <param name="start_y" value="$(arg start_y)"/>
    <param name="start_yaw" value="$(arg start_yaw)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="rate_factor" value="$(arg rate_factor)"/>
    <param name="cameras" value="$(arg cameras)"/>
  </node>
</launch>
