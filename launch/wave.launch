<?xml version="1.0"?>
<!-- A domino wave in real time: roslaunch domino_sim wave.launch [arg:=value ...]
     The node is /domino_sim; its parameters come from config/paper.yaml (scene and physics)
     and config/node.yaml (publishing), overridden by the arguments below. -->
<launch>
  <arg name="count" default="30" doc="number of dominoes"/>
  <arg name="spacing_ratio" default="1.8" doc="face-to-face gap over thickness, lambda/T, (0, 10]"/>
  <arg name="squareness" default="7" doc="exponents: one value or m,n,p, each in [2, 40]"/>
  <arg name="seed" default="1" doc="seed of the placement deviations"/>
  <arg name="real_time_factor" default="1.0" doc="simulated s per wall s; 0 = as fast as possible"/>
  <arg name="rviz" default="false" doc="open rviz with config/wave.rviz"/>
  <arg name="record" default="false" doc="record a bag of /tf, markers, contact events and wave state"/>
  <arg name="bag" default="domino_sim.bag" doc="bag path when record is true (relative: to ROS_HOME, ~/.ros by default)"/>
  <arg name="record_overwrite" default="false" doc="recording may replace an existing file at bag (false: refused, the file is kept)"/>
  <arg name="auto_push" default="true" doc="start with domino 1 pushed (false: call /domino_sim/push)"/>
  <arg name="shutdown_on_finish" default="false" doc="end the launch when the wave has finished"/>
  <arg name="config" default="$(find domino_sim)/config/paper.yaml" doc="scene and physics parameters"/>
  <arg name="node_config" default="$(find domino_sim)/config/node.yaml" doc="publishing options"/>
  <arg name="rviz_config" default="$(find domino_sim)/config/wave.rviz"/>

  <param name="/use_sim_time" value="true"/>

  <node pkg="domino_sim" type="domino_sim_node" name="domino_sim" output="screen" required="true">
    <rosparam file="$(arg config)" command="load"/>
    <rosparam file="$(arg node_config)" command="load"/>
    <param name="count" value="$(arg count)"/>
    <param name="spacing_ratio" value="$(arg spacing_ratio)"/>
    <param name="squareness" value="$(arg squareness)" type="str"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="record" value="$(arg record)"/>
    <param name="bag" value="$(arg bag)"/>
    <param name="record_overwrite" value="$(arg record_overwrite)"/>
    <param name="auto_push" value="$(arg auto_push)"/>
    <param name="shutdown_on_finish" value="$(arg shutdown_on_finish)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
