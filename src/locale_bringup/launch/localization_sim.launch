<launch>
  <!-- Coarse-level localization on the simulated ROME in the default building: simulator, HIMM mapper,
       locale manager, localizer, the delivery planner (send it a room: `deliver "EB 320"`) and rviz
       (rviz/localization.rviz); planner:=false runs teleop instead (map by hand, recognised when the Scan
       goes off). The trained database (required) comes from `make locales`
       (out/eb_floor3.locales.yaml of the source tree: the default world's locales with the dataset's map
       sets as training patterns). -->
  <arg name="world" default="$(find locale_bringup)/maps/eb_floor3.world.yaml"/>
  <arg name="database"/>
  <arg name="planner" default="true"/>
  <!-- With the planner the robot starts in the corridor facing along it; with teleop, before EB 330's door. -->
  <arg name="start_locale" default="$(eval '' if planner else 'door_d330')"/>
  <arg name="start_x" default="15.0"/>
  <arg name="start_y" default="1.2"/>
  <arg name="start_yaw" default="0.0"/>
  <arg name="rate_factor" default="1.0"/>
  <arg name="seed" default="1"/>
  <arg name="out_dir" default="$(env HOME)/.ros/locale_maps"/>
  <arg name="rviz" default="true"/>
  <arg name="teleop" default="$(eval not planner)"/>

  <include file="$(find locale_sim_ros)/launch/rome_simulator.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="start_locale" value="$(arg start_locale)"/>
    <arg name="start_x" value="$(arg start_x)"/>
    <arg name="start_y" value="$(arg start_y)"/>
    <arg name="start_yaw" value="$(arg start_yaw)"/>
    <arg name="rate_factor" value="$(arg rate_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>
  <include file="$(find locale_mapping)/launch/himm_mapper.launch">
    <arg name="save_directory" value="$(arg out_dir)"/>
    <arg name="locale_frame" value="$(eval 'delivery_locale' if planner else 'odom')"/>
  </include>
  <!-- The simulator's world frame is the building frame the database's locale frames are given in. -->
  <include file="$(find locale_bringup)/launch/localization_nodes.launch">
    <arg name="database" value="$(arg database)"/>
    <arg name="building_frame" value="world"/>
    <arg name="planner" value="$(arg planner)"/>
  </include>
  <node if="$(arg teleop)" pkg="locale_sim_ros" type="rome_teleop.py" name="rome_teleop" launch-prefix="xterm -e"
        output="screen"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find locale_bringup)/rviz/localization.rviz"/>
</launch>
