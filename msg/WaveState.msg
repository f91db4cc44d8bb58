# State of the running wave, ~10 Hz, latched. Published on /domino_sim/wave_state.
Header header               # stamp: ROS time; frame_id: world
uint32 episode              # restart counter, 1 for the first scene
float64 sim_time            # seconds since the episode began (s)
float64 real_time_factor    # achieved simulated seconds per wall second over the last period
uint32 front                # highest domino index hit so far (1 before any contact)
float64 wave_speed          # latest intrinsic speed V_i = 2 (lambda+T) / (t_(i+1) - t_(i-1)) (m/s); 0 before
float64[] tilt_deg          # tilt of each domino from the vertical (deg), index 0 = domino_1
uint32 awake                # bodies integrated in the last step (the others sleep)
uint32 contacts             # contacts with overlap in the last step (domino-domino and floor)
uint64 contact_events       # contact events published in this episode so far
float64 kinetic_energy      # total kinetic energy (J)
string status               # running, paused, finished or error
string message              # why, when status is error; that the node falls behind real time; else empty
uint32 count                # number of dominoes in this episode
float64 spacing_ratio       # lambda / T of this episode
float64[] squareness        # [m, n, p] of this episode
float64 v_inf               # mean speed over dominoes 15..N-2 once known (m/s); 0 before
float64 pitch                # lambda + T: distance between neighbouring dominoes (m)
string end_reason           # running; last_domino (the last domino was hit) or stopped (none hit for end_quiet_time), once nothing moves faster than end_speed
float64 end_time            # sim_time at which the wave was found to have ended (s); 0 while running
bool pushed                 # domino 1 has been set off in this episode (auto_push, or ~push)
