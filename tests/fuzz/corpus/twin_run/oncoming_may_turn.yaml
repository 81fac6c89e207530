# The paper's CARLA case at 1/10 scale. An oncoming car (1.5 m/s) either goes straight on or
# turns left across the ego's lane into the south arm, where it stops across the ego's lane
# for about 5 s (yielding to someone on the south crosswalk) before it drives on; another car
# crosses the intersection northbound before the ego gets there (the grey obstacle of the
# paper's ST graph). The turn shows at about 5.2 s, when a car holding 2.5 m/s is about
# 1.4 m from the turning car's path: betting on 'straight' leaves no room to stop.
name: oncoming_may_turn
description: An oncoming car may turn left across the ego's lane and stop there; another car crosses the intersection first.
scene: intersection
duration: 18.0
ego:
  path: [[-15.0, -0.3], [12.0, -0.3]]
  speed: 2.5
  goal: 23.0
  limits: {v_max: 2.5, a_min: -3.0, a_max: 1.5, j_min: -10.0, j_max: 10.0}
  weights: {v_ref: 2.5}
agents:
  - name: oncoming
    type: car
    size: [0.58, 0.31]
    futures:
      - name: straight
        probability: 0.7
        path: [[8.0, 0.3], [-15.0, 0.3]]
        speed: 1.5
      - name: turns_left
        probability: 0.3
        path: [[8.0, 0.3], [0.6, 0.3], [0.1, 0.1], [-0.2, -0.25], [-0.3, -0.7], [-0.3, -12.0]]
        speed: [[5.8, 1.5], [6.0, 0.0], [10.8, 0.0], [11.3, 1.5]]
    truth: turns_left
  - name: crossing
    type: car
    size: [0.58, 0.31]
    futures:
      - name: passes
        path: [[0.3, -8.3], [0.3, 12.0]]
        speed: 2.0
observation_noise: {position: 0.02, heading: 0.02}
seed: 1
expectations:
  # the delayed-decision planner: never a collision, always the goal, under every truth
  - planner: multi
    collided: false
    reached_goal: true
    min_clearance_m: 0.1
  # likely truth: it slows without stopping and is clearly sooner than conservative, which
  # brakes for the unlikely future every time
  - planner: multi
    truth: {oncoming: straight}
    min_speed_at_least_mps: 1.5
    time_to_goal_vs: {planner: conservative, at_most_ratio: 0.93}
  # unlikely truth: the lane stays blocked, so it stops - gently, having slowed beforehand
  - planner: multi
    truth: {oncoming: turns_left}
    stopped: true
    max_brake_decel_at_most_mps2: 2.0
  # betting on the likely future: fine when it comes true; when it does not, the reveal
  # comes too late, and it collides or brakes at its limit
  - planner: most_likely
    truth: {oncoming: straight}
    collided: false
  - planner: most_likely
    truth: {oncoming: turns_left}
    any_of:
      - {collided: true}
      - {max_brake_decel_at_least_mps2: 2.5}
  # yielding to every future is safe too
  - planner: conservative
    collided: false
    reached_goal: true

#%car.yaml
# The twin's 1/10-scale car (models/car.xml). Three parts:
#   calibration — what the bridge believes (vesc_ackermann: DriveCommand -> ERPM, servo);
#   hardware    — what the car really does with those commands (the twin's VESC + servo
#                 emulation turns ERPM and servo positions into MuJoCo actuator targets);
#   geometry    — what the planner needs of the body.
# Sources and derivations: models/README.md. tests/twin/car/car_config_test.cc checks this file
# against car.xml and that the calibration inverts the hardware.

calibration:
  speed_to_erpm_gain: 4614.0            # ERPM per m/s (F1TENTH vesc_ackermann default)
  speed_to_erpm_offset: 0.0             # ERPM
  steering_angle_to_servo_gain: -0.8355 # servo units per rad (negative: larger servo = right)
  steering_angle_to_servo_offset: 0.5304 # servo position that steers straight (F1TENTH trim)
  servo_min: 0.1804                     # = offset - 0.4189 * 0.8355 (full left)
  servo_max: 0.8804                     # = offset + 0.4189 * 0.8355 (full right)
  erpm_limit: 23250                     # |ERPM| the bridge never exceeds (about 5.04 m/s)
  wheelbase: 0.3302                     # m, for odometry yaw rate v tan(delta) / L
  max_steering_angle: 0.4189            # rad

hardware:
  motor_pole_pairs: 2          # 4-pole sensorless BLDC (Traxxas Velineon 3500 class)
  gear_ratio: 12.0794          # motor turns per wheel turn; makes 4614 ERPM per m/s exact
  wheel_radius: 0.05           # m
  erpm_limit: 23250            # VESC firmware ERPM limit
  motor_kv: 3500               # rpm per volt; torque constant Kt = 60 / (2 pi kv) N m / A
  motor_current_max: 35.0      # A, VESC motor current limit (drive and brake)
  servo_center: 0.5304         # servo position of straight wheels
  servo_rad_per_unit: -1.196888  # steering angle per servo unit (linkage) = 1 / -0.8355
  max_steering_angle: 0.4189   # rad, where the linkage saturates
  steering_rate: 3.2           # rad/s, no-load servo slew rate

geometry:
  footprint_length: 0.58       # m, bumper to bumper
  footprint_width: 0.31        # m, outside of the tyres
  rear_axle_to_centre: 0.1651  # m, from the rear axle forward to the footprint centre
  track: 0.24                  # m, wheel centre to wheel centre across an axle
