# bodyfollow configuration, written by `bodyfollow config show`.
# Every key is required; each is described above it and in docs/configuration.md.
# Check a file with `bodyfollow config check FILE`.

# Robot model and control loop.
robot:
  # Robot model (URDF) file, relative to the data folder ($BODYFOLLOW_DATA_DIR if set, else the
  # source tree).
  # text, not empty
  urdf: "models/tiago_dual_omni/tiago_dual_omni.urdf"

  # Rate of the control loop: how often operator input is turned into robot commands.
  # integer, Hz, 10 .. 1000
  control_rate: 100

# Baseline hybrid interface and coupled egocentric control (docs/controller.md).
controller:
  # Headset -> head pan/tilt (Algorithm 1, line 5).
  head:
    # Downward offset: tilt = headset elevation - pitch_offset, so a level headset looks 30 deg down
    # into the manipulation workspace (paper: 30 deg; public baseline: 0.52 rad).
    # number, rad, 0.0 .. 1.0
    pitch_offset: 0.52

    # Lowest pan target (turned right). Public baseline -1.24 rad: the URDF limit -1.309 less the
    # 0.07 rad soft-limit margin. Also theta_p bound of eq. 3.
    # number, rad, -1.309 .. 0.0
    pan_min: -1.24

    # Highest pan target (turned left). Public baseline 1.24 rad (URDF 1.309 - 0.07).
    # number, rad, 0.0 .. 1.309
    pan_max: 1.24

    # Lowest tilt target (looking down). Public baseline -0.98 rad (URDF -1.047 + 0.07). The lower
    # theta_t bound of eq. 2.
    # number, rad, -1.0472 .. 0.0
    tilt_min: -0.98

    # Highest tilt target (looking up). Public baseline 0.72 rad (URDF 0.785 - 0.07). The upper
    # theta_t bound of eq. 2.
    # number, rad, 0.0 .. 0.7854
    tilt_max: 0.72

    # First-order low-pass on the pan/tilt targets; 0 turns it off (the paper describes no filter).
    # number, s, 0.0 .. 2.0
    filter_time_constant: 0.0

  # Arm clutch, homing and gripper (Algorithm 1, lines 6-12).
  arms:
    # End-effector displacement per metre of controller displacement since the clutch engaged
    # (public baseline: 1, target = EE at activation + controller displacement).
    # number, 0.1 .. 10.0
    translation_scale: 1.0

    # The target orientation also follows the controller's rotation since activation (relative, like
    # the translation); false holds the orientation latched at activation.
    # true/false
    follow_rotation: true

    # The target rides with the torso (moves up by the torso's travel since activation), as the
    # public baseline's IK chain from torso_lift_link does; false keeps it fixed in base_footprint.
    # true/false
    target_follows_torso: true

    # Joint goal of the menu button, arm_{side}_1..7 (TIAGo++ final 'home' tuck motion of PAL's
    # motions file; both arms take the same values).
    # 7 numbers, rad, each -3.1416 .. 3.927
    home: [-1.1, 1.4679, 2.714, 1.7095, -1.5708, 1.3898, 0.0]

    # Homing ends (arm paused) when every joint is this close to its home value (TIAGo's arm
    # trajectory goal tolerance 0.02 rad).
    # number, rad, 0.001 .. 0.5
    home_tolerance: 0.02

    # Homing ends (arm paused, reported) after this long even if not home (PAL's home motion takes
    # 4.5 s; not in the paper).
    # number, s, 0.5 .. 120.0
    home_timeout: 10.0

    # Homing is one synchronised joint-space move, as play_motion interpolates: every joint along
    # the straight line to home, the one that needs longest at this fraction of its velocity limit
    # (safety.joints.arm_velocity). Chosen: the simulated arm's servos follow a target moving at 0.4
    # of the URDF limits; at 1 the shoulder lagged at half its limit and the joints fell out of
    # step.
    # number, 0.05 .. 1.0
    home_speed: 0.4

  # Torso steps (baseline) and speed v_T (eqs. 2, 4, 6).
  torso:
    # Torso speed v_T of eqs. 2, 4 and 6 (the paper gives no number; TIAGo's torso_lift_joint
    # velocity limit, 0.07 m/s, is the bound and the default).
    # number, m/s, 0.001 .. 0.07
    speed: 0.07

    # Baseline: torso travel per right-touchpad up/down press (paper: 0.05 m).
    # number, m, 0.001 .. 0.35
    step: 0.05

    # Lowest torso target: below it only upward motion is commanded (public baseline guard 0.07 m,
    # keeping the arms clear of the base).
    # number, m, 0.0 .. 0.35
    min_position: 0.07

    # Highest torso target (torso_lift_joint upper limit 0.35 m).
    # number, m, 0.0 .. 0.35
    max_position: 0.35

  # Base speeds per speed mode (touchpad, eqs. 3, 5).
  base:
    # Base translation speed in fast mode: touchpad, and v_x, v_y of eq. 5 (public baseline 0.10
    # m/s; the paper gives v_x, v_y no number). Omni base limit 1.0.
    # number, m/s, 0.0 .. 1.0
    translation_speed_fast: 0.1

    # Base translation speed in slow mode, near obstacles (public baseline 0.03 m/s).
    # number, m/s, 0.0 .. 1.0
    translation_speed_slow: 0.03

    # Base rotation speed in fast mode: touchpad, and alpha_M * omega_b of eq. 3 (public baseline
    # 0.31 rad/s). TIAGo++ omni limit 1.396 rad/s.
    # number, rad/s, 0.0 .. 1.396
    rotation_speed_fast: 0.31

    # Base rotation speed in slow mode (public baseline 0.11 rad/s).
    # number, rad/s, 0.0 .. 1.396
    rotation_speed_slow: 0.11

  # Touchpad press detection (Algorithm 1, lines 13-15).
  touchpad:
    # An axis counts only when the pad is pressed and |axis| exceeds this (public baseline 0.1).
    # number, 0.0 .. 0.9
    dead_zone: 0.1

    # One axis wins over the other when it exceeds it by this much (public baseline 0.2, right pad:
    # torso vs rotation). On the left pad, neither winning means a diagonal.
    # number, 0.0 .. 1.0
    dominance: 0.2

  # Head -> torso and base rotation (eqs. 2-3).
  perception_coupling:
    # lambda_theta of eqs. 2-3: a threshold sits at this fraction of the head range's bound in its
    # direction (paper: 0.5).
    # number, 0.05 .. 1.0
    activation_ratio: 0.5

    # Tilt from which the eq. 2 thresholds are measured: thresholds at tilt_center + lambda (bound -
    # tilt_center). Paper: 0 (eq. 2 as written). With the 0.52 rad pitch offset a level headset maps
    # to tilt -0.52, past the lower threshold -0.49; -0.52 measures from the level gaze instead
    # (docs/controller.md).
    # number, rad, -1.0472 .. 0.7854
    tilt_center: 0.0

    # Once eq. 2 fires it stays on until the tilt is this far back inside its threshold (paper:
    # none, 0).
    # number, rad, 0.0 .. 0.5
    tilt_hysteresis: 0.0

    # Hysteresis band of eq. 3 (paper: none, 0).
    # number, rad, 0.0 .. 0.5
    pan_hysteresis: 0.0

  # End effectors -> torso and base translation (eqs. 4-5): the control region.
  manipulation_coupling:
    # Below it an active end effector drives the base backward (eq. 5). Not in the paper; 0.10 m in
    # base_footprint, just behind the home grasp frames (x 0.17), i.e. a hand pulled in against the
    # body.
    # number, m, -1.0 .. 1.5
    x_min: 0.1

    # Above it the base drives forward (eq. 5). Not in the paper; 0.70 m, about 0.74 m ahead of the
    # shoulders (x -0.036), 78 % of the arm's 0.94 m from shoulder to grasp frame: before it
    # straightens into a singularity, and 0.15 m past the edge of a table the base may come to
    # (front 0.36 m + safety stop 0.15 m + 0.04 m).
    # number, m, -1.0 .. 1.5
    x_max: 0.7

    # Below it the base drives right (eq. 5). Not in the paper; -0.50 m, about 0.31 m outboard of
    # the right shoulder (y -0.19).
    # number, m, -1.5 .. 1.5
    y_min: -0.5

    # Above it the base drives left (eq. 5). Not in the paper; 0.50 m, about 0.31 m outboard of the
    # left shoulder (y 0.19).
    # number, m, -1.5 .. 1.5
    y_max: 0.5

    # Below it the torso lowers (eq. 4). Not in the paper; 0.50 m above the floor, about 0.35 m
    # below the shoulders at torso 0.15 (z 0.845): low shelves.
    # number, m, 0.0 .. 2.0
    z_min: 0.5

    # Above it the torso rises (eq. 4). Not in the paper; 1.00 m, about 0.15 m above the shoulders
    # at torso 0.15: upper shelves. Tables (0.7-0.8 m) sit inside.
    # number, m, 0.0 .. 2.0
    z_max: 1.0

    # Once a boundary of eqs. 4-5 fires it stays on until the end effector is this far back inside
    # (paper: none, 0).
    # number, m, 0.0 .. 0.2
    hysteresis: 0.0

    # End-effector position the rules read: this tick's target (default: pushing a hand beyond reach
    # still moves the body) or the measured pose.
    # one of: target, measured
    signal: target

  # Per-channel mode: baseline, coupled or both.
  modes:
    # Torso height: right touchpad up/down (baseline), head tilt and end-effector height (coupled,
    # eqs. 2, 4, 6), or coupled with the touchpad overriding while pressed (both). Default coupled:
    # Table I, coupled egocentric column.
    # one of: baseline, coupled, both
    torso: coupled

    # Base rotation: right touchpad left/right (baseline) or head pan (coupled, eq. 3).
    # one of: baseline, coupled, both
    base_rotation: coupled

    # Base vx: left touchpad (baseline) or end-effector x against the workspace region (coupled,
    # eqs. 5, 7).
    # one of: baseline, coupled, both
    base_forward_backward: coupled

    # Base vy: left touchpad (baseline) or end-effector y against the workspace region (coupled,
    # eqs. 5, 7).
    # one of: baseline, coupled, both
    base_sideways: coupled

  # Input acceptance: what is rejected with a safe hold.
  input:
    # A quaternion is rejected when |norm - 1| exceeds this. XR runtimes deliver floats normalised
    # to about 1e-7; 1e-3 admits round-off, not corruption.
    # number, 1e-09 .. 0.1
    quaternion_tolerance: 0.001

    # Largest |value| accepted in any position, angle or touchpad field (time excepted): far beyond
    # anything physical, small enough that no sum overflows.
    # number, 1.0 .. 1e+12
    max_magnitude: 1e+06

    # Longest time step integrated at once (torso target, head filter); a longer gap, e.g. after a
    # stall, is integrated as this and reported.
    # number, s, 0.001 .. 10.0
    max_time_step: 0.1

# Arm inverse kinematics: one-shot search and teleoperation tracking (docs/ik.md).
ik:
  # Which solution a one-shot solve returns: the first found (speed), or, searching the whole
  # budget, the closest to the seed (distance) or the best conditioned (manipulability). TRAC-IK's
  # default: speed.
  # one of: speed, distance, manipulability
  solve_type: speed

  # One-shot search: damped least squares with random restarts, interleaved with runs of a
  # bound-constrained SQP (interleaved), or either alone.
  # one of: interleaved, dls_only, slsqp_only
  strategy: interleaved

  # A pose is reached when both the position error norm (m) and the rotation error angle (rad) are
  # at most this (TRAC-IK's default eps 1e-5, there per component).
  # number, m or rad, 1e-09 .. 0.01
  tolerance: 1e-05

  # Metres of position error one radian of orientation error counts as, when a target cannot be
  # reached exactly (closest feasible configuration) and in the search's steps.
  # number, m/rad, 0.01 .. 10.0
  orientation_weight: 0.2

  # Wall-clock budget of a one-shot solve when the caller supplies a clock (TRAC-IK default 5 ms).
  # number, s, 1e-05 .. 10.0
  timeout: 0.005

  # Iteration budget of a one-shot solve (forward kinematics + Jacobian evaluations; about 1 us
  # each, so the default is about the timeout): with it alone, results are reproducible bit for bit.
  # integer, 1 .. 100000000
  max_iterations: 5000

  # A damped least squares attempt that has not converged after this many iterations is abandoned
  # for a random restart.
  # integer, 2 .. 10000
  iterations_per_attempt: 40

  # Interleaved strategy: after this many failed damped least squares attempts, one SQP run from a
  # random start.
  # integer, 1 .. 1000
  dls_attempts_per_slsqp: 32

  # Evaluations (forward kinematics + Jacobian) of one SQP run.
  # integer, 2 .. 100000
  slsqp_evaluations: 60

  # Seed of the solver's own random restarts; every solve starts from it, so the same inputs give
  # the same output.
  # integer, 0 .. 2147483647
  seed: 1

  # Teleoperation tracking (IkSolver::track).
  teleop:
    # Per-step joint change is at most velocity_scale x the URDF velocity limit x dt (1: the joint's
    # own limit).
    # number, 0.01 .. 1.0
    velocity_scale: 1.0

    # A tracking solution whose joint-space change (Euclidean norm) exceeds this is rejected and the
    # current joints are held (public baseline: pi/3).
    # number, rad, 0.001 .. 3.1416
    max_joint_jump: 1.0471975511965976

    # Tracking keeps revolute joints this far inside their limits (MoveIt Servo's default joint
    # limit margin, 0.1 rad).
    # number, rad, 0.0 .. 0.5
    limit_margin: 0.1

    # Tracking keeps prismatic joints (torso lift) this far inside their limits (TIAGo's torso_eps,
    # 0.02 m).
    # number, m, 0.0 .. 0.1
    prismatic_limit_margin: 0.02

    # Soft margins: when a tracking step cannot reach its target outside the limit margins, it may
    # use this fraction of them (1: up to the limits themselves, never past them); 0 keeps the
    # margins hard.
    # number, 0.0 .. 1.0
    margin_yield: 0.7

    # While the target moves, the joints drift toward mid-range in the null space of the pose, by
    # this fraction of one step's motion at a limit (0 at mid-range): it keeps the arm away from
    # limits and from postures that cannot follow; 0 disables it.
    # number, 0.0 .. 1.0
    posture_gain: 0.8

    # Look-ahead on the operator's motion: the target's velocity over the last step, extrapolated
    # this many steps; when that predicted target would be out of reach at the velocity limits, the
    # self-motion of this step heads for where it can be reached. 0 disables it.
    # integer, 0 .. 1000
    lookahead_steps: 30

    # The elbow (a chain joint named *_4_joint, TIAGo's arm_{side}_4_joint) is near the straight arm
    # below this angle; there a tracking step that would bend it further toward its lower limit
    # takes instead a solution within the step that does not, if there is one: the elbow keeps to
    # the side of the straight arm with the room to follow. 0 disables it.
    # number, rad, 0.0 .. 1.0
    elbow_straight_band: 0.2

    # Iteration budget of one tracking step (forward kinematics + Jacobian evaluations); from the
    # previous solution a reachable target takes 2-4.
    # integer, 1 .. 10000
    max_iterations: 60

    # Wall-clock bound of one tracking step, when the caller supplies a clock.
    # number, s, 1e-05 .. 0.1
    timeout: 0.001

# Safety layer: watchdog, base damping, elbow and end-effector rules, joint limits, singularities
# (docs/safety.md).
safety:
  # Operator-input watchdog on monotonic time.
  watchdog:
    # Operator input older than this (monotonic arrival time) is stale: base and torso velocities
    # zero in the same tick, arms and head held (MoveIt Servo incoming_command_timeout 0.1 s; PAL
    # twist_mux uses 0.5 s).
    # number, s, 0.005 .. 1.0
    timeout: 0.1

  # Base speed mode by workspace area.
  speed_mode:
    # Once slow, the base centre must be this far inside the fast region to turn fast again (no
    # flicker on the boundary; chosen, 5 cm).
    # number, m, 0.0 .. 1.0
    hysteresis: 0.05

    # Fast mode when the scene defines no fast region (default false: slow, the conservative
    # choice).
    # true/false
    fast_without_region: false

  # Base damping toward laser obstacles and velocity caps.
  base:
    # Half the base footprint length along x; clearances are measured from this rectangle (TIAGo++
    # omni collision box 0.717 m).
    # number, m, 0.05 .. 2.0
    half_length: 0.3585

    # Half the base footprint width along y (omni collision box 0.497 m).
    # number, m, 0.05 .. 2.0
    half_width: 0.2485

    # Clearance at which the velocity component toward a laser obstacle starts to be reduced (public
    # baseline: motion toward an obstacle zeroed at 0.5 m).
    # number, m, 0.01 .. 5.0
    slow_distance: 0.5

    # Clearance at and below which no velocity toward the obstacle is allowed; between stop and slow
    # distance the component is scaled linearly (chosen: 0.15 m; the base arrives there already
    # slowed to near zero, and from the 0.10 m/s fast speed the omni base's 1 m/s^2 deceleration
    # needs 5 mm).
    # number, m, 0.0 .. 5.0
    stop_distance: 0.15

    # Clearance below which the GUI shows the obstacle red (public baseline's inner warning ring,
    # 0.55 m).
    # number, m, 0.0 .. 5.0
    warning_distance: 0.55

    # A laser point within this distance of a point with a smaller clearance is taken as the same
    # obstacle surface, and only each surface's nearest point constrains the motion, so the base can
    # slide along a wall (chosen: 0.3 m, more than the spacing of scan points at the slow distance,
    # less than a doorway).
    # number, m, 0.0 .. 2.0
    surface_radius: 0.3

    # Cap on |vx| and |vy| of every base command (omni base limit 1.0 m/s).
    # number, m/s, 0.0 .. 1.0
    max_linear_speed: 1.0

    # Cap on |wz| of every base command (TIAGo++ omni limit used by the base config, 1.396 rad/s).
    # number, rad/s, 0.0 .. 2.09
    max_angular_speed: 1.396

  # Elbow proximity alert and arm hold.
  elbows:
    # An elbow closer than this to a furniture box (or, with use_laser, horizontally to a laser
    # point) raises its alert and holds its arm (chosen: 8 cm; the paper gives no number).
    # number, m, 0.0 .. 1.0
    alert_distance: 0.08

    # The alert clears only beyond alert_distance + hysteresis (no flicker).
    # number, m, 0.0 .. 0.5
    hysteresis: 0.03

    # Also measure elbows against laser points (walls not in the scene description).
    # true/false
    use_laser: true

    # A laser point this close (horizontally) to a furniture box's footprint is that box, measured
    # exactly in 3-D, not a wall (chosen: 3 cm, beyond a base laser's range noise; 0 counts every
    # point as a wall).
    # number, m, 0.0 .. 0.5
    furniture_tolerance: 0.03

  # End-effector motion toward furniture, and the base/torso motions it blocks.
  end_effectors:
    # An end effector below a furniture top and closer than this to its side may not move toward it
    # (chosen: 5 cm, half the gripper's width).
    # number, m, 0.0 .. 0.5
    side_clearance: 0.05

    # An end effector above a top and closer than this may move down only to touch_clearance
    # (chosen: 3 cm, more than a hand moves in one tick, so a hand coming down is caught before it
    # passes touch_clearance).
    # number, m, 0.0 .. 0.5
    top_clearance: 0.03

    # The closest a guarded fingertip comes to a top from above; no motion down below it (chosen: 2
    # mm, the pinch grasp of the study's cloth, whose 10 mm particles the pads reach only with their
    # tips 2 mm above the table; just below top_clearance, a hand stops about where it enters the
    # zone).
    # number, m, 0.0 .. 0.5
    touch_clearance: 0.002

    # The base may not translate toward furniture while an end effector below its top is
    # horizontally closer than this to it (chosen: 10 cm, one second of fast base motion).
    # number, m, 0.0 .. 1.0
    base_block_distance: 0.1

    # The torso may not lower while an end effector above a top is closer than this to it (chosen: 5
    # cm, under a second of torso travel at 0.07 m/s).
    # number, m, 0.0 .. 1.0
    torso_block_distance: 0.05

    # A base axis direction is blocked when the unit direction toward the furniture has a component
    # above this along it (0.2: within about 78 deg of the axis).
    # number, 0.0 .. 1.0
    direction_dead_band: 0.2

  # Joint position margin, velocity and per-tick limits after IK.
  joints:
    # Lower position limit of arm joints 1..7 (TIAGo++ URDF, F/T wrist).
    # 7 numbers, rad, each -6.3 .. 6.3
    arm_lower: [-1.1781, -1.1781, -0.7854, -0.3927, -2.0944, -1.4137, -2.0944]

    # Upper position limit of arm joints 1..7 (TIAGo++ URDF, F/T wrist).
    # 7 numbers, rad, each -6.3 .. 6.3
    arm_upper: [1.5708, 1.5708, 3.927, 2.3562, 2.0944, 1.4137, 2.0944]

    # Velocity limit of arm joints 1..7 (TIAGo++ URDF).
    # 7 numbers, rad/s, each 0.0 .. 10.0
    arm_velocity: [1.95, 1.95, 2.35, 2.35, 1.95, 1.76, 1.76]

    # Targets stay this far inside the limits of joints 1..7: MoveIt Servo's joint_limit_margin 0.1
    # rad, except where PAL's home pose (arms.home) lies closer to a stop and would become
    # unreachable: joint 1 (home 0.078 rad from its stop) 0.07 rad, PAL's soft-limit margin for
    # joints 1-4, and joint 6 (home 0.024 rad from its F/T-limited stop) 0.02 rad, PAL's margin for
    # joints 5-7.
    # 7 numbers, rad, each 0.0 .. 0.5
    arm_margin: [0.07, 0.1, 0.1, 0.1, 0.1, 0.02, 0.1]

    # Largest change of any arm joint target in one tick, whatever the time step (chosen: 0.1 rad, 1
    # rad/s at a 10 Hz loop; at 100 Hz the velocity limit binds).
    # number, rad, 0.0 .. 1.0
    arm_max_step: 0.1

    # torso_lift_joint lower limit.
    # number, m, -1.0 .. 1.0
    torso_lower: 0.0

    # torso_lift_joint upper limit.
    # number, m, -1.0 .. 1.0
    torso_upper: 0.35

    # torso_lift_joint velocity limit (TIAGo++ URDF 0.07 m/s).
    # number, m/s, 0.0 .. 1.0
    torso_velocity: 0.07

    # Torso targets stay this far inside its limits (PAL torso_eps 0.02 m).
    # number, m, 0.0 .. 0.1
    torso_margin: 0.02

    # Largest torso target change in one tick (chosen: 1 cm; a 0.05 m baseline step is spread over
    # ticks at the velocity limit).
    # number, m, 0.0 .. 0.35
    torso_max_step: 0.01

    # Lower limit of head pan, tilt.
    # 2 numbers, rad, each -3.2 .. 3.2
    head_lower: [-1.309, -1.0472]

    # Upper limit of head pan, tilt.
    # 2 numbers, rad, each -3.2 .. 3.2
    head_upper: [1.309, 0.7854]

    # Velocity limit of head pan, tilt (TIAGo URDF 3.0 rad/s).
    # 2 numbers, rad/s, each 0.0 .. 10.0
    head_velocity: [3.0, 3.0]

    # Head targets stay this far inside the limits (MoveIt Servo 0.1 rad).
    # number, rad, 0.0 .. 0.5
    head_margin: 0.1

    # Largest head target change in one tick (chosen: 0.1 rad).
    # number, rad, 0.0 .. 1.0
    head_max_step: 0.1

    # Finger target lower limit.
    # number, m, 0.0 .. 0.1
    finger_lower: 0.0

    # Finger target upper limit (0.045 m fully open).
    # number, m, 0.0 .. 0.1
    finger_upper: 0.045

    # Longest time step the velocity limits integrate over (a stall is not a licence for a large
    # jump; the controller's input.max_time_step is 0.1 s).
    # number, s, 0.001 .. 1.0
    max_time_step: 0.1

  # Arm slow-down and halt near singularities.
  singularity:
    # Above this condition number of the arm Jacobian the arm's joint steps are scaled down linearly
    # (MoveIt Servo lower_singularity_threshold 17).
    # number, 1.0 .. 1e+06
    slow_condition: 17.0

    # At and above this the arm halts, unless the step lowers the condition number (MoveIt Servo
    # hard_stop_singularity_threshold 30).
    # number, 1.0 .. 1e+06
    halt_condition: 30.0

# Thresholds of the study's measures (`bodyfollow metrics`, docs/measures.md).
measures:
  # Object manipulation time starts when the end effector enters the ball of this radius around the
  # target: the object for a grasp, the target region's centre for a place (paper, Sec. IV: 0.3 m).
  # number, m, 0.01 .. 5.0
  manipulation_region_radius: 0.3

  # An arm is near a joint limit while any of its joints is within this distance of its lower or
  # upper URDF limit; each rising edge is one joint-limit event (MoveIt Servo default: 0.1 rad).
  # number, rad, 0.0 .. 1.0
  joint_limit_margin: 0.1

  # An arm is near a singularity while the condition number kappa = sigma_max / sigma_min of its 6x7
  # Jacobian (torso_lift_link to arm tool link) is above this; each rising edge is one singularity
  # event (MoveIt Servo starts slowing at 17).
  # number, 1.0 .. 1e+06
  singularity_condition: 17.0

# Operator display: frame size, panel placement and the extents of the back and top views
# (docs/display.md).
display:
  # Frame width (desktop default 1280).
  # integer, px, 160 .. 7680
  width: 1280

  # Frame height (desktop default 720).
  # integer, px, 120 .. 4320
  height: 720

  # Side of the back and top views (stacked at the right edge), as a fraction of the frame height.
  # number, 0.1 .. 0.49
  panel_fraction: 0.44

  # Gap between panels and the frame edge, as a fraction of the frame height.
  # number, 0.0 .. 0.1
  margin_fraction: 0.015

  # Font size multiplier (1: height / 45).
  # number, 0.5 .. 3.0
  text_scale: 1.0

  # Opacity of the dark panel backgrounds over the camera image.
  # number, 0.0 .. 1.0
  panel_opacity: 0.72

  # Lateral extent either side of the robot shown in the back view.
  # number, m, 0.3 .. 3.0
  back_view_half_width: 1.0

  # Height above the floor shown in the back view.
  # number, m, 0.5 .. 3.0
  back_view_height: 1.75

  # Distance around the robot shown in the top view (1.2 m: just beyond the outer warning ring, so
  # the robot and the coupled region are large enough to read).
  # number, m, 0.5 .. 5.0
  top_view_radius: 1.2

  # Inner warning ring of the mini-map; a sector with an obstacle closer than this turns red
  # (baseline GUI: 0.55 m).
  # number, m, 0.1 .. 5.0
  minimap_near_ring: 0.55

  # Outer warning ring of the mini-map (baseline GUI: 1.0 m).
  # number, m, 0.1 .. 5.0
  minimap_warn_ring: 1.0

  # Task time shown by the timer (baseline GUI: 300 s).
  # number, s, 1.0 .. 36000.0
  task_time_limit: 300.0
