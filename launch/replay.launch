<?xml version="1.0"?>
<!-- Replay a domino_sim bag: roslaunch domino_sim replay.launch bag:=/abs/path/wave.bag [arg:=value ...]
     rosbag play with clock publishing (/clock from the bag) and /use_sim_time true, and rviz with
     config/wave.rviz (rviz:=false for none, e.g. headless). The node's bags are self-contained
     (markers carry their triangles) and refresh every marker and frame once a second, so a
     replay that starts in the middle (start:=T) shows the whole scene within a second.
     /use_sim_time is set to true on the master and left so (as wave.launch does). -->
<launch>
  <arg name="bag" doc="the bag to play (an absolute path: roslaunch runs rosbag in ROS_HOME)"/>
  <arg name="rviz" default="true" doc="open rviz with rviz_config (false: no viewer)"/>
  <arg name="rviz_config" default="$(find domino_sim)/config/wave.rviz"/>
  <arg name="start" default="0" doc="seconds into the bag to start (rosbag play -s)"/>
  <arg name="duration" default="0" doc="seconds of the bag to play (rosbag play -u); 0 = to the end"/>
  <arg name="rate" default="1.0" doc="playback speed factor (rosbag play -r)"/>
  <arg name="loop" default="false" doc="play the bag again and again (rosbag play -l)"/>
  <arg name="keep_alive" default="false" doc="stay up after the end of the bag (rosbag play -k): the launch (and rviz) end with the bag otherwise"/>
  <arg name="topics" default="" doc="space-separated topics to play (empty: all)"/>
  <arg name="wait_for_subscribers" default="false" doc="start playing once every played topic has a subscriber (use with topics)"/>

  <param name="/use_sim_time" value="true"/>

  <node pkg="rosbag" type="play" name="replay" required="true" output="screen"
        args="$(eval ' '.join(['--clock', '-s', str(arg('start')), '-r', str(arg('rate'))]
                            + (['-u', str(arg('duration'))] if float(arg('duration')) > 0 else [])
                            + (['-l'] if arg('loop') else []) + (['-k'] if arg('keep_alive') else [])
                            + (['--wait-for-subscribers'] if arg('wait_for_subscribers') else [])
                            + [arg('bag')] + (['--topics', arg('topics')] if arg('topics') else [])))"/>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
