<launch>
  <!-- Coarse-level localization on the simulated ROME in the default building: simulator, HIMM mapper,
       locale manager and localizer, teleop and rviz (rviz/localization.rviz). The trained database comes
       from `make locales` (out/eb_floor3.locales.yaml: the default world's locales with the dataset's map
       sets as training patterns). -->
  <arg name="world" default="$(dirname)/../maps/eb_floor3.world.yaml"/>
  <arg name="database" default="$(dirname)/../out/eb_floor3.locales.yaml"/>
  <arg name="start_locale" default="door_d330"/>
  <arg name="rate_factor" default="1.0"/>
  <arg name="seed" default="1"/>
  <arg name="out_dir" default="$(dirname)/../out"/>
  <arg name="rviz" default="true"/>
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
  <!-- The simulator's world frame is the building frame the database's locale frames are given in. -->
  <include file="$(dirname)/localization_nodes.launch">
    <arg name="database" value="$(arg database)"/>
    <arg name="building_frame" value="world"/>
  </include>
  <node if="$(arg teleop)" pkg="locale_sim_ros" type="rome_teleop.py" name="rome_teleop" launch-prefix="xterm -e"
        output="screen"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/../rviz/localization.rviz"/>
</launch>
