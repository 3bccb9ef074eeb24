<launch>
  <!-- make bench: randomised deliveries in the default building (the whole system of localization_sim.launch
       without rviz), judged by ground truth; the summary goes into the results file (make bench: out/results.json) under
       "delivery". -->
  <arg name="database"/>
  <arg name="runs" default="50"/>
  <arg name="seed" default="1"/>
  <!-- The mapper's lateral-motion vision needs every camera frame: on two cores, 3x real time is measured safe. -->
  <arg name="rate_factor" default="3.0"/>
  <arg name="results"/>
  <include file="$(find locale_bringup)/launch/localization_sim.launch">
    <arg name="database" value="$(arg database)"/>
    <arg name="rate_factor" value="$(arg rate_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="rviz" value="false"/>
    <arg name="planner" value="true"/>
  </include>
  <node pkg="locale_delivery" type="delivery_bench.py" name="delivery_bench" required="true" output="screen"
        args="--world $(find locale_bringup)/maps/eb_floor3.world.yaml --runs $(arg runs) --seed $(arg seed) --results $(arg results)"/>
</launch>
