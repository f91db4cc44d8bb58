cmake_minimum_required(VERSION 3.10)
project(domino_sim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
option(DOMINO_SIM_NATIVE "compile the DEM core with -march=native" OFF)

# catkin snapshots the devel environment at configure time; without this directory the
# snapshot has an empty PYTHONPATH and Python rostests cannot import domino_sim (P3). The
# devel space is build/devel here, <ws>/devel in a catkin workspace (CATKIN_DEVEL_PREFIX).
if(DEFINED CATKIN_DEVEL_PREFIX)
  file(MAKE_DIRECTORY ${CATKIN_DEVEL_PREFIX}/lib/python3/dist-packages)
else()
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/devel/lib/python3/dist-packages)
endif()

find_package(catkin REQUIRED COMPONENTS
  roscpp rospy std_msgs std_srvs geometry_msgs visualization_msgs rosgraph_msgs
  tf2_ros tf2_msgs diagnostic_msgs diagnostic_updater rosbag dynamic_reconfigure
  message_generation)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tsl-robin-map REQUIRED)

add_message_files(FILES ContactEvent.msg WaveState.msg)
add_service_files(FILES Restart.srv Step.srv PushDomino.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)
generate_dynamic_reconfigure_options(cfg/Wave.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES domino_sim_core
  CATKIN_DEPENDS message_runtime std_msgs geometry_msgs
)

# ---------------------------------------------------------------------------
# DEM core: Eigen, yaml-cpp and the standard library only (no catkin, no ROS)
add_library(domino_sim_core
  src/core/broad_phase.cpp
  src/core/contact.cpp
  src/core/contact_cache.cpp
  src/core/contact_state.cpp
  src/core/episode_runner.cpp
  src/core/force.cpp
  src/core/forces.cpp
  src/core/integrator.cpp
  src/core/layout.cpp
  src/core/mesh.cpp
  src/core/metrics.cpp
  src/core/model.cpp
  src/core/narrow_phase.cpp
  src/core/pair_batch.cpp
  src/core/param_table.cpp
  src/core/params.cpp
  src/core/scene.cpp
  src/core/sleep.cpp
  src/core/superquadric.cpp
  src/core/world.cpp
  src/core/world_rest.cpp
)
target_include_directories(domino_sim_core PUBLIC include ${EIGEN3_INCLUDE_DIRS})
target_link_libraries(domino_sim_core PUBLIC yaml-cpp tsl::robin_map)
# calls inside the library need not go through the PLT (no symbol of it is interposed)
target_compile_options(domino_sim_core PRIVATE -Wall -Wextra -fno-semantic-interposition)
# the batched pair solver's copies per instruction set must give the same bits: no fused
# multiply-adds; its lanes compute both sides of a select and take sqrt as an instruction,
# which -fno-trapping-math and -fno-math-errno let the vectorizer do (the values are IEEE
# either way; nothing reads the FP flags or errno)
set_source_files_properties(src/core/pair_batch.cpp PROPERTIES COMPILE_OPTIONS
  "-ffp-contract=off;-fno-trapping-math;-fno-math-errno")
if(DOMINO_SIM_NATIVE)
  target_compile_options(domino_sim_core PUBLIC -march=native)
endif()

# batch tool: one scene without ROS, as fast as the machine allows
add_executable(domino_run src/tools/domino_run.cpp src/tools/run_report.cpp src/tools/param_list.cpp)
target_include_directories(domino_run PRIVATE src/tools)
target_link_libraries(domino_run domino_sim_core nlohmann_json::nlohmann_json)
target_compile_definitions(domino_run PRIVATE
  DOMINO_SIM_DEFAULT_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config/paper.yaml")
target_compile_options(domino_run PRIVATE -Wall -Wextra)

# ---------------------------------------------------------------------------
# ROS layer: the only code that includes ros/ros.h
add_library(domino_sim_ros
  src/ros/bag_recorder.cpp
  src/ros/contact_publisher.cpp
  src/ros/episode_clock.cpp
  src/ros/marker_publisher.cpp
  src/ros/params.cpp
  src/ros/sim_node.cpp
  src/ros/tf_publisher.cpp
)
target_include_directories(domino_sim_ros PUBLIC include ${catkin_INCLUDE_DIRS} ${CATKIN_DEVEL_PREFIX}/include)
target_link_libraries(domino_sim_ros domino_sim_core ${catkin_LIBRARIES})
add_dependencies(domino_sim_ros ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)
target_compile_options(domino_sim_ros PRIVATE -Wall -Wextra)

add_executable(domino_sim_node src/nodes/domino_sim_node.cpp)
target_link_libraries(domino_sim_node domino_sim_ros)

catkin_install_python(PROGRAMS
  scripts/restart_and_wait.py scripts/live_wave_speed.py scripts/wave_speed_from_bag.py
  scripts/frame_origin.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# ---------------------------------------------------------------------------
# install space: `cmake --build build --target install` (or catkin_make install) gives a
# prefix from which `source <prefix>/setup.bash; roslaunch domino_sim wave.launch` runs
# (msg/srv and the dynamic_reconfigure code install themselves, package.xml too)
# installed binaries find the package's libraries without LD_LIBRARY_PATH (lib/domino_sim/x
# -> lib/, the libraries next to each other), so the prefix can also be used unsourced
set_target_properties(domino_sim_node domino_run PROPERTIES INSTALL_RPATH "\$ORIGIN/..")
set_target_properties(domino_sim_ros PROPERTIES INSTALL_RPATH "\$ORIGIN")
install(TARGETS domino_sim_node domino_run
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS domino_sim_core domino_sim_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/domino_sim/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
# config/: paper.yaml (domino_run's default, found next to the installed executable),
# node.yaml, wave.rviz; launch/; the .cfg
install(DIRECTORY config launch cfg DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# benchmarks: the stability map and the onset error (plain, BENCHMARKS.md), the kernels (Google Benchmark)
add_executable(stability_map bench/stability_map.cpp)
target_link_libraries(stability_map domino_sim_core)
# binary collisions against dt and the contact onset's phase (doc/onset.md)
add_executable(onset_error bench/onset_error.cpp)
target_link_libraries(onset_error domino_sim_core)
# the energy's largest rise after the wave, per seed (doc/accuracy.md, "Hard cases")
add_executable(energy_rise bench/energy_rise.cpp)
target_link_libraries(energy_rise domino_sim_core)
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_step bench/bench_step.cpp)
  target_link_libraries(bench_step domino_sim_core benchmark::benchmark)
endif()
# side by side with LIGGGHTS and Bullet: `--target bench_peers` only (bench/peers/README.md)
add_subdirectory(bench/peers)

# ---------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  # core tests: plain gtest, no ROS master
  foreach(t superquadric contact contact_fuzz force world param_table params metrics scene mesh alloc golden
          model broad_phase contact_cache narrow_phase forces contact_state integrator sleep
          world_rest episode_runner layout layout_physics hard_cases pair_batch onset)
    catkin_add_gtest(test_core_${t} test/core/test_${t}.cpp test/core/sim_test_context.cpp)
    target_include_directories(test_core_${t} PRIVATE test/core)
    target_link_libraries(test_core_${t} domino_sim_core ${GTEST_MAIN_LIBRARIES})
    target_compile_definitions(test_core_${t} PRIVATE
      DOMINO_SIM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endforeach()
  # the ROS node: rostests, each on rostest's own master (loopback only, see scripts/ros_env.sh)
  find_package(rostest REQUIRED)
  foreach(t api wave restart pause bag bad_params blowup finish faults two_scenes layout)
    add_rostest(test/ros/${t}.test DEPENDENCIES domino_sim_node)
  endforeach()
  add_test(NAME test_bag_sigint COMMAND ${CATKIN_DEVEL_PREFIX}/env.sh bash ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/test_bag_sigint.sh)
  add_test(NAME test_double_launch COMMAND ${CATKIN_DEVEL_PREFIX}/env.sh bash ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/test_double_launch.sh $<TARGET_FILE:domino_run>)
  add_test(NAME test_marker_bag COMMAND ${CATKIN_DEVEL_PREFIX}/env.sh bash ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/test_marker_bag.sh)
  add_test(NAME test_clients COMMAND ${CATKIN_DEVEL_PREFIX}/env.sh bash ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/test_clients.sh)
  catkin_add_gtest(test_node_options test/ros/test_node_options.cpp)
  target_link_libraries(test_node_options domino_sim_ros ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_node_options PRIVATE DOMINO_SIM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  # user-facing scripts keep the user's ROS_MASTER_URI / ROS_IP / ROS_HOSTNAME / ROS_HOME
  add_test(NAME test_ros_env COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/tools/test_ros_env.sh)
  # the catkin workspace flow (catkin_make, rosrun) and its install space (catkin_make
  # install, roslaunch and domino_run from it): a build of its own, so it runs alone
  add_test(NAME test_deploy COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/test_deploy.sh)
  set_tests_properties(test_deploy PROPERTIES RUN_SERIAL TRUE TIMEOUT 900)
  add_test(NAME test_rviz_snapshot COMMAND ${CATKIN_DEVEL_PREFIX}/env.sh bash ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/test_rviz_snapshot.sh)
  # the batch tool's command line and JSON contract
  add_test(NAME test_domino_run_cli
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/tools/test_domino_run.py
            $<TARGET_FILE:domino_run> ${CMAKE_CURRENT_SOURCE_DIR}/config/paper.yaml)
  # the physics held to the paper reproduction (REPRODUCTION.md): reduced runs, trends and speeds
  add_test(NAME test_paper_trends
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/paper/test_paper_trends.py
            $<TARGET_FILE:domino_run> ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(test_paper_trends PROPERTIES TIMEOUT 600)
  # paper.yaml, the README table and cfg/Wave.cfg against the typed tables
  add_executable(node_option_list test/ros/node_option_list.cpp src/tools/param_list.cpp)
  target_include_directories(node_option_list PRIVATE src/tools)
  target_link_libraries(node_option_list domino_sim_ros nlohmann_json::nlohmann_json)
  add_test(NAME test_param_table
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/tools/test_param_table.py
            $<TARGET_FILE:domino_run> $<TARGET_FILE:node_option_list> ${CMAKE_CURRENT_SOURCE_DIR})
endif()
