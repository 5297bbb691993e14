# Parameters of the twinhull_ros node `predictor` (docs/ros_interface.md).
# Use: predictor --ros-args --params-file config/predictor.yaml
# Floating-point parameters must be written with a decimal point (5.0, not 5): ROS 2 types
# parameters from YAML and rejects an integer for a double parameter.
/**:
  ros__parameters:
    # RAO database (.npz) and predictor profile (YAML); empty = the shipped TW1 files,
    # found in the installed share directory or the source tree (config/databases/tw1.npz,
    # config/profiles/tw1.yaml).
    database_path: ''
    profile_path: ''
    # Frame of every output: body axes (x forward, y port, z up), REP 103.
    frame_id: base_link
    # Navigation (odometry or TwistStamped speed) older than this [s] is reported STALE.
    input_timeout_s: 2.0
    # A sea state older than this [s] is reported STALE (wave sensors give one per record).
    sea_state_timeout_s: 30.0
    # Rate [Hz] of the periodic /diagnostics update and staleness check.
    publish_rate_hz: 1.0
    # Highest prediction rate [Hz]: faster inputs are merged (the newest wins, at most
    # 1/rate late). 0.0 = predict and publish on every input message.
    max_output_rate_hz: 1.0
    # Speeds down to minus this [m/s] (a ship at rest whose log reads a little sternway)
    # are predicted at zero speed; a larger sternway is outside the database.
    sternway_tolerance_m_s: 0.1
    # 'north': wave_from_deg in the sea state is true, clockwise from north; the heading
    # comes from odometry. 'bow': wave_from_deg is clockwise from the bow (TwistStamped).
    wave_direction_reference: north
    # Executor of the predictor executable: 'events' (rclpy.experimental.EventsExecutor:
    # about half the CPU per message; falls back to 'single_threaded' with a warning where
    # it is unavailable) or 'single_threaded' (the classic SingleThreadedExecutor).
    executor: events
    # The predictor executable runs the middleware's timed-event threads (Fast DDS
    # 'dds.ev.*') under SCHED_BATCH: the timer that every publication restarts then no
    # longer preempts the publishing thread (Linux; docs/ros_interface.md, Performance).
    batch_middleware_timers: true
