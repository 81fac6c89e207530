# The paper's example scene (appendix, k = 5 agents, m = 4 futures): pedestrian 'ped' (Fig. 1's,
# walks on or crosses and waits at the centre line) and oncoming car 'oncoming' (waits behind
# the parked car, or overtakes it through the ego's lane) have two futures each; the parked
# car, a car driving ahead of the ego and an oncoming car that passes early are certain.
name: five_agents
description: The paper's example scene - five agents, a pedestrian and an oncoming car with two futures each (four joint futures).
scene: street
duration: 20.0
ego:
  path: [[-10.0, -0.3], [16.0, -0.3]]
  speed: 2.5
  goal: 24.0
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
  - name: oncoming
    type: car
    size: [0.58, 0.31]
    futures:
      - name: waits_behind
        probability: 0.7
        path: [[18.0, 0.3], [10.0, 0.3]]
        speed: [[4.6, 1.5], [5.0, 0.0]]
      - name: overtakes
        probability: 0.3
        path: [[18.0, 0.3], [10.6, 0.3], [9.8, -0.05], [8.2, -0.05], [7.4, 0.3], [-15.0, 0.3]]
        speed: 1.5
    truth: overtakes
  - name: parked
    type: car
    size: [0.58, 0.31]
    futures:
      - name: parked
        path: [[9.0, 0.3], [8.0, 0.3]]
        speed: 0.0
  - name: lead
    type: car
    size: [0.58, 0.31]
    futures:
      - name: drives_on
        path: [[-3.0, -0.3], [40.0, -0.3]]
        speed: 2.5
  - name: early
    type: car
    size: [0.58, 0.31]
    futures:
      - name: passes
        path: [[4.0, 0.3], [-40.0, 0.3]]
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
    truth: {ped: walks_on, oncoming: waits_behind}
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
    truth: {ped: walks_on, oncoming: waits_behind}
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
  wheelbase: 0.05
  max_steering_angle: 0.4189            # rad

hardware:
  motor_pole_pairs: 2          # 4-pole sensorless BLDC (Traxxas Velineon 3500 class)
  gear_ratio: 12.0794          # motor turns per wheel turn; makes 4614 ERPM per m/s exact
  wheel_radius: 0.01
  erpm_limit: 23250            # VESC firmware ERPM limit
  motor_kv: 10000
  motor_current_max: 1
  servo_center: 0.5304         # servo position of straight wheels
  servo_rad_per_unit: -1.196888  # steering angle per servo unit (linkage) = 1 / -0.8355
  max_steering_angle: 0.01
  steering_rate: 0.1

geometry:
  footprint_length: 0.05
  footprint_width: 0.05
  rear_axle_to_centre: 0
  track: 0.05
