# The ROS API of the domino_sim node: names and types that clients rely on (checked by
# test_api.py). Extend it; do not rename.
node: /domino_sim
topics:
  /clock: rosgraph_msgs/Clock
  /tf: tf2_msgs/TFMessage
  /tf_static: tf2_msgs/TFMessage
  /domino_sim/markers: visualization_msgs/MarkerArray
  /domino_sim/contact_events: domino_sim/ContactEvent
  /domino_sim/wave_state: domino_sim/WaveState
  /diagnostics: diagnostic_msgs/DiagnosticArray
services:
  /domino_sim/restart: domino_sim/Restart
  /domino_sim/pause: std_srvs/Trigger
  /domino_sim/resume: std_srvs/Trigger
  /domino_sim/step: domino_sim/Step
  /domino_sim/push: std_srvs/Trigger
  /domino_sim/record: std_srvs/SetBool
  /domino_sim/push_domino: domino_sim/PushDomino
  /domino_sim/set_parameters: dynamic_reconfigure/Reconfigure
parameters:
  /use_sim_time: true
frames:
  parent: world
  pattern: domino_{i}     # i = 1..N, no padding
# fields that clients read or set (a message may gain fields; these never go away)
fields:
  domino_sim/WaveState: [header, episode, sim_time, real_time_factor, front, wave_speed, tilt_deg,
                         awake, contacts, contact_events, kinetic_energy, status, message, count,
                         spacing_ratio, squareness, v_inf, pitch, end_reason, end_time, pushed]
  domino_sim/RestartRequest: [spacing_ratio, squareness, count, seed, mu_dd, mu_df, restitution,
                              omega0, params, layout]
  domino_sim/PushDominoRequest: [domino, direction, omega]
  domino_sim/RestartResponse: [success, message]
  domino_sim/ContactEvent: [header, episode, sim_time, body_a, body_b, kind, point, normal, overlap,
                            normal_force, tangential_force, normal_speed, height, duration]
