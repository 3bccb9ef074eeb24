<launch>
  <!-- The HIMM mapper alone, with its parameters. The topic arguments rename the configuration's topics
       (empty: as the configuration lists them): a transducer pattern with {k} (the index) or {name} (the
       last part of the listed name), e.g. sonar_topic:=/p3dx/sonar_{k}; camera_topics a YAML list. -->
  <arg name="config" default="$(find locale_mapping)/config/rome_sensors.yaml"/>
  <arg name="save_directory" default="$(env HOME)/.ros/locale_maps"/>
  <arg name="locale_frame" default="odom"/>
  <arg name="sonar_topic" default=""/>
  <arg name="ir_topic" default=""/>
  <arg name="bumper_topic" default=""/>
  <arg name="laser_topic" default=""/>
  <arg name="camera_topics" default=""/>
  <arg name="odom_topic" default=""/>

  <node pkg="locale_mapping" type="himm_mapper" name="himm_mapper" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="save_directory" value="$(arg save_directory)"/>
    <param name="locale_frame" value="$(arg locale_frame)"/>
    <param if="$(eval sonar_topic != '')" name="sonar/topic_pattern" value="$(arg sonar_topic)"/>
    <param if="$(eval ir_topic != '')" name="infrared/topic_pattern" value="$(arg ir_topic)"/>
    <param if="$(eval bumper_topic != '')" name="bumper/topic_pattern" value="$(arg bumper_topic)"/>
    <param if="$(eval laser_topic != '')" name="laser/topic_pattern" value="$(arg laser_topic)"/>
    <rosparam if="$(eval camera_topics != '')" param="vision/topics" subst_value="true">$(arg camera_topics)</rosparam>
    <param if="$(eval odom_topic != '')" name="vision/odom_topic" value="$(arg odom_topic)"/>
  </node>
</launch>
