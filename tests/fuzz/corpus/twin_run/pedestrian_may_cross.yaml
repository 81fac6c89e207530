# The paper's Fig. 1 at 1/10 scale. A pedestrian walks along the ego's own kerb (y = -0.85)
# towards the car at 0.45 m/s (1.4 m/s Froude-scaled) and may turn right at the crosswalk
# (x = 4.8, t = 4.9 s) to cross; a crossing pedestrian stops at the centre line for 3 s (the
# far lane is busy), so the ego's lane is blocked from about 5.1 s to 10 s: no easing off
# lets the car pass behind, the 'crosses' future needs a stop. The futures separate when it
# turns; a car holding 2.5 m/s is then about 1.2 m from the crossing, too close to stop.
name: pedestrian_may_cross
description: A pedestrian walks along the ego's kerb towards the car and may turn right to cross at the crosswalk.
scene: street
duration: 16.0
ego:
  path: [[-10.0, -0.3], [14.0, -0.3]]
  speed: 2.5
  goal: 21.5
  limits: {v_max: 2.5, a_min: -3.0, a_max: 1.5, j_min: -10.0, j_max: 10.0}
  weights: {v_ref: 2.5}
agents:
  - name: ped
    type: pedestrian
    size: [0.3, 0.3]
    futures:
      - name: walks_on
        probability: 0.8
        path: [[7.0, -0.85], [4.8, -0.85], [-12.0, -0.85]]
        speed: 0.45
      - name: crosses
        probability: 0.2
        path: [[7.0, -0.85], [4.8, -0.85], [4.8, 2.0]]
        speed: [[6.75, 0.45], [6.85, 0.0], [9.8, 0.0], [9.9, 0.45]]
    truth: crosses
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
    truth: {ped: walks_on}
    min_speed_at_least_mps: 1.5
    time_to_goal_vs: {planner: conservative, at_most_ratio: 0.93}
  # unlikely truth: the lane stays blocked, so it stops - gently, having slowed beforehand
  - planner: multi
    truth: {ped: crosses}
    stopped: true
    max_brake_decel_at_most_mps2: 2.0
  # betting on the likely future: fine when it comes true; when it does not, the reveal
  # comes too late, and it collides or brakes at its limit
  - planner: most_likely
    truth: {ped: walks_on}
    collided: false
  - planner: most_likely
    truth: {ped: crosses}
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
