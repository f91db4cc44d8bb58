# Options of the domino_sim node itself (the scene and physics keys are in paper.yaml).
# Loaded by launch/wave.launch into the node's private namespace (/domino_sim/...).
# Each line: key: default  # meaning (unit); range. The table in src/ros/params.cpp is the
# source; test_node_options checks that this file matches it.
real_time_factor: 1.0      # simulated seconds per wall second; 0 = as fast as possible (-); [0, 1000]
tf_rate: 60.0              # TF, markers and /clock rate, in simulated time (Hz); [1, 1000]
state_rate: 10.0           # wave_state rate, in simulated time (Hz); [0.1, 100]
tf_refresh_period: 1.0     # every frame and every marker (floor, dominoes) is republished this often, moved or not, in simulated and in wall time: a bag played from the middle or a late viewer has the whole scene within this (s); [0.01, 100]
auto_push: true            # start with domino 1 pushed by omega0; false: call ~push (-); true|false
floor_events: true         # publish domino-floor contact events too (-); true|false
contact_markers: false     # draw the current contact points (-); true|false
frame_prefix: ""           # prefix of every TF frame and marker frame_id, e.g. left/ (left/world, left/domino_3, left/floor); empty: the plain names (-); empty, or letters, digits, _ and / (e.g. left/)
publish_clock: true        # publish /clock; false for the second of two scenes on one master, whose viewers then use the first's clock (-); true|false
marker_mode: auto          # mesh: one inline mesh per domino, shared: one local STL file per shape (same machine only; the node's bag gets the mesh inline), box; auto: mesh up to mesh_max_count, then box (-); auto|mesh|shared|box
mesh_resolution: 8         # cells per box-face edge of a domino mesh, 12 n^2 triangles (-); [1, 32]
mesh_max_count: 200        # auto draws per-domino meshes up to this many dominoes, then boxes (-); [0, 100000]
marker_moving_speed: 0.005 # drawn as toppling when its speed or spin times radius exceeds this (m/s); (0, 10]
marker_standing_tilt: 0.03490658503988659  # drawn as standing below this tilt, 2 degrees (rad); (0, 1.5708]
record: false              # record a bag from the start; see also the ~record service (-); true|false
bag: domino_sim.bag        # bag path; relative paths are relative to the node's working directory (-); a writable file path
record_overwrite: false    # recording (record or the ~record service) may replace an existing file at bag; false: refused, the file is kept (-); true|false
shutdown_on_finish: false  # exit once the wave has finished (-); true|false
clock_start: 1.0           # ROS time of the first episode's start (s); (0, 1e9]
