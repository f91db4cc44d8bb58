<?xml version="1.0"?>
<!-- A domino wave in real time: roslaunch domino_sim wave.launch [arg:=value ...]
     The node is /domino_sim (/<ns>/domino_sim with ns:=...); its parameters come from
     config/paper.yaml (scene and physics) and config/node.yaml (publishing), overridden by the
     arguments below. /use_sim_time: set to true (use_sim_time:=false leaves it alone) and left
     so when the launch ends (roslaunch restores no parameter); on a master of your own, set it
     back with `rosparam set /use_sim_time false`.
     Two scenes side by side on one master, in one rviz (fixed frame world):
       roslaunch domino_sim wave.launch ns:=left frame_prefix:=left/ origin_y:=-0.1
       roslaunch domino_sim wave.launch ns:=right frame_prefix:=right/ origin_y:=0.1 publish_clock:=false
     (one /clock only: the second follows the first's; run both at the same real_time_factor). -->
<launch>
  <arg name="count" default="30" doc="number of dominoes"/>
  <arg name="spacing_ratio" default="1.8" doc="face-to-face gap over thickness, lambda/T, (0, 10]"/>
  <arg name="squareness" default="7" doc="exponents: one value or m,n,p, each in [2, 40]"/>
  <arg name="seed" default="1" doc="seed of the placement deviations"/>
  <arg name="layout" default="" doc="a layout file (doc/layouts.md; an absolute path, e.g. $(find domino_sim)/config/layouts/s_curve.yaml) instead of the straight row"/>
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
  <arg name="ns" default="/" doc="namespace of the node (/: /domino_sim; left: /left/domino_sim)"/>
  <arg name="frame_prefix" default="" doc="prefix of the TF frames and marker frame_ids, e.g. left/ (empty: world, domino_i, floor)"/>
  <arg name="origin_x" default="0" doc="with a frame_prefix: x of PREFIX/world in world (m), a static transform"/>
  <arg name="origin_y" default="0" doc="with a frame_prefix: y of PREFIX/world in world (m)"/>
  <arg name="publish_clock" default="true" doc="publish /clock (false for a second scene on the same master)"/>
  <arg name="use_sim_time" default="true" doc="set /use_sim_time true (it stays set after the launch); false: leave it alone"/>

  <param if="$(arg use_sim_time)" name="/use_sim_time" value="true"/>

  <group ns="$(arg ns)">
  <!-- clear_params: the node reads its launch inputs only, never what a former run left on the
       parameter server (the reconfigure server writes every field there) -->
  <node pkg="domino_sim" type="domino_sim_node" name="domino_sim" output="screen" required="true"
        clear_params="true">
    <rosparam file="$(arg config)" command="load"/>
    <rosparam file="$(arg node_config)" command="load"/>
    <param name="count" value="$(arg count)"/>
    <param name="spacing_ratio" value="$(arg spacing_ratio)"/>
    <param name="squareness" value="$(arg squareness)" type="str"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="layout" value="$(arg layout)" type="str"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="record" value="$(arg record)"/>
    <param name="bag" value="$(arg bag)"/>
    <param name="record_overwrite" value="$(arg record_overwrite)"/>
    <param name="auto_push" value="$(arg auto_push)"/>
    <param name="shutdown_on_finish" value="$(arg shutdown_on_finish)"/>
    <param name="frame_prefix" value="$(arg frame_prefix)" type="str"/>
    <param name="publish_clock" value="$(arg publish_clock)"/>
  </node>
  <!-- a prefixed scene's own world, placed in the common world frame -->
  <node if="$(eval arg('frame_prefix') != '')" pkg="domino_sim" type="frame_origin.py" name="origin"
        args="$(eval ' '.join([str(arg('origin_x')), str(arg('origin_y')), '0 world', arg('frame_prefix').strip('/') + '/world']))"/>
  </group>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
