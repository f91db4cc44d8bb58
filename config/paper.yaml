# domino_sim parameters: the paper's scene (Lu, Third & Mueller, Granular Matter 16, 2014,
# Section 2 and Table 1). Flat keys, SI units. The same keys are accepted as key=value by
# domino_run, as ROS parameters of the node, and (the scene ones) by the restart service.
# Each line: key: default  # meaning (unit); range. The table in src/core/params.cpp is the
# source (`domino_run --list`); test_param_table checks that this file matches it.
# `restitution` ((0, 1]) is not a line of its own: it sets eta_n and eta_t.
# Retired: pair_window (the broad phase finds every overlapping pair; accepted with a warning).

# --- scene -------------------------------------------------------------------
count: 30              # number of dominoes N (-); [1, 100000]
spacing_ratio: 1.8     # face-to-face gap over thickness lambda/T (-); (0, 10]; paper 1.0, 1.8, 2.6
squareness: [7, 7, 7]  # exponents [m, n, p] (x thickness, y width, z height) (-); one value or three (m,n,p), each in [2, 40]
seed: 1                # seed of the placement deviations (-); [0, 2147483647]
position_noise: 0.0005 # largest horizontal placement deviation, uniform in a disc (m); [0, 0.01]
omega0: 10.0           # initial angular velocity of domino 1 about its leading bottom edge (rad/s); [0, 200]
layout: ""             # dominoes laid out by a file (doc/layouts.md) instead of the straight row (-); a YAML or CSV layout file, or empty

# --- domino (43.2 x 21.9 x 7.7 mm commercial plastic domino) -----------------
thickness: 0.0077      # T, along the row (m); (0, 1]
width: 0.0219          # W, across the row (m); (0, 1]
height: 0.0432         # H (m); (0, 1]
density: 631.0         # rho (kg/m^3); (0, 100000]
mass_model: superquadric  # mass and inertia of the superquadric, or of the same-size cuboid (-); superquadric|cuboid

# --- contact law, Eqs. (1)-(2) ---------------------------------------------------
kn: 10000.0            # normal stiffness of one particle (N/m); (0, 1e9]; pairs and floor use kn/2
kt: 5000.0             # tangential stiffness of one particle (N/m); (0, 1e9]
eta_n: 0.194           # normal damping factor (-); [0, 1); e_n = 0.54 by the paper's relation
eta_t: 0.194           # tangential damping factor (-); [0, 1)
mu_dd: 0.11            # domino-domino friction (-); [0, 10]
mu_df: 0.90            # domino-floor (rubber sheet) friction (-); [0, 10]
friction_model: spring # Eq. 2 spring with history, or dynamic: k_t delta_t term off (-); spring|dynamic
overlap_model: support # pair overlap: support points along the midway normal, line through the midway point (LIGGGHTS), or least (the penetration depth, ~4x cost) (-); support|line|least
tangential_cap: paper  # Coulomb cap: Eq. 2 (spring+damping <= mu kn dn) or liggghts (spring <= mu |Fn|, damping only sticking) or total (Eq. 2 against mu |Fn|) (-); paper|liggghts|total
onset_correction: none # normal dashpot at a contact's first step: none (Eq. 1), fraction (x tau/dt) or midpoint (x 1/2 + tau/dt); doc/onset.md (-); none|fraction|midpoint
no_attraction: true    # max(0, .) of Eq. (1); false only for checks (-); true|false

# --- numerics ----------------------------------------------------------------------
dt: 5.0e-5             # time step (s); (0, 0.001]; and at most 1/10 of a collision
integrator: ab3        # Adams-Bashforth 3 (paper), velocity Verlet, symplectic Euler (-); ab3|verlet|euler
gravity: 9.81          # along -z (m/s^2); [0, 100]
box_margin: 2.0e-4     # narrow-phase boxes grow by min(box_margin, box_margin_ratio x smallest half length) (m); (0, 0.01]
box_margin_ratio: 0.05 # (-); (0, 1]
broadphase_margin: 1.0e-3  # broad-phase boxes are enlarged by this; refreshed after a body moved this far (m); [0, 0.1]
pair_batch: true       # solve the contacts of a step together, up to 8 at a time in SIMD lanes: the pair solves with their geometry, and the floor contacts (-); true|false
sleep: true            # skip bodies that, with all they touch, have been still for sleep_time (-); true|false
sleep_speed: 0.002     # still below this speed, and spin times radius (m/s); (0, 1]
sleep_time: 0.05       # stillness needed before a body sleeps (s); (0, 10]
still_drift: 2.0e-6    # still also while within this of where the still period began (m); (0, 0.001]
still_angle: 1.0e-4    # the same for the orientation (rad); (0, 0.1]
wake_overlap: 2.0e-7   # a sleeper wakes when a contact with an awake body changes overlap by more (m); (0, 0.001]
max_overlap_ratio: 0.5 # blow-up bound: pair overlap / smaller smallest half length, floor overlap / smallest full length (-); (0, 1]

# --- batch runs ----------------------------------------------------------------------
t_end: 1.5             # simulated time of a domino_run; auto: until the wave has ended (s); (0, 1e6] or auto
t_end_max: 10000.0     # the longest run of t_end=auto (s); (0, 1e6]
end_quiet_time: 0.5    # the wave has ended once the last domino is hit or none has been for this long, and nothing moves faster than end_speed (s); (0, 1000]
end_speed: 0.01        # ... faster than this: speed, or spin times radius (m/s); (0, 10]
sample_dt: 0.001       # interval of the tilt time series in the JSON; 0 = none (s); [0, 10]
tilt_dense_max_count: 1000  # the JSON has the dense tilt matrix tilt.deg only up to this many dominoes (-); [0, 100000]
