<launch>
  <!-- The simulated ROME on the default floor with the HIMM mapper, teleoperation and rviz. -->
  <arg name="world" default="$(find locale_bringup)/maps/eb_floor3.world.yaml"/>
  <arg name="start_locale" default="door_d330"/>
  <arg name="rate_factor" default="1.0"/>
  <arg name="seed" default="1"/>
  <arg name="out_dir" default="$(env HOME)/.ros/locale_maps"/>
  <arg name="rviz" default="true"/>
  <!-- The teleop needs a terminal: an xterm here, or run rome_teleop.py yourself with teleop:=false. -->
  <arg name="teleop" default="true"/>

  <include file="$(find locale_sim_ros)/launch/rome_simulator.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="start_locale" value="$(arg start_locale)"/>
    <arg name="rate_factor" value="$(arg rate_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>
  <include file="$(find locale_mapping)/launch/himm_mapper.launch">
    <arg name="save_directory" value="$(arg out_dir)"/>
  </include>
  <node if="$(arg teleop)" pkg="locale_sim_ros" type="rome_teleop.py" name="rome_teleop" launch-prefix="xterm -e"
        output="screen"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find locale_bringup)/rviz/rome_sim.rviz"/>
</launch>
