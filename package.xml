<?xml version="1.0"?>
<package format="3">
  <name>domino_sim</name>
  <version>0.1.0</version>
  <description>
    Real-time 3D superquadric DEM of domino waves (Lu, Third and Mueller, Granular Matter 16,
    2014), as a ROS-free core library, a batch tool and a ROS 1 node that publishes TF,
    markers, contact events and the wave state.
  </description>
  <maintainer email="domino_sim@example.com">domino_sim developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <!-- DEM core -->
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <build_depend>robin-map-dev</build_depend>
  <build_depend>nlohmann-json-dev</build_depend>

  <!-- ROS layer -->
  <depend>roscpp</depend>
  <depend>rospy</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>rosbag</depend>
  <depend>dynamic_reconfigure</depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>parallel</exec_depend>

  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>benchmark</test_depend>

  <!-- benchmarks only: bench/peers (target bench_peers) builds Bullet's box dominoes;
       optional at configure time, never needed by all, tests or the node -->
  <build_depend>bullet</build_depend>
</package>
