# A car on the cross street (lane x = +0.3, driving +y) comes up from the south. It either
# passes the junction or brakes to stop before the ego's lane; the two are identical for the
# first 3 s, so the ego has to approach and wait long enough to see which (the paper's RC
# case). A passing car is in the ego's lane from about 4.2 s to 4.8 s, where a car holding
# 2.5 m/s from x = -10.1 would be; the futures separate at about 3.7 s. Stopping is the more
# likely future (0.7), so betting on it meets a passing car with no room left to brake.
name: crossing_car_may_yield
description: A car on the cross street either passes the junction or stops to yield.
scene: intersection
duration: 16.0
ego:
  path: [[-10.1, -0.3], [12.0, -0.3]]
  speed: 2.5
  goal: 20.0
  limits: {v_max: 2.5, a_min: -3.0, a_max: 1.5, j_min: -10.0, j_max: 10.0}
  weights: {v_ref: 2.5}
agents:
  - name: cross
    type: car
    size: [0.58, 0.31]
    futures:
      - name: passes
        probability: 0.3
        path: [[0.3, -7.0], [0.3, 12.0]]
        speed: 1.5
      - name: stops
        probability: 0.7
        # 4.5 m at 1.5 m/s, then a 2 s stop over the last 1.5 m: halts at y = -1.0
        path: [[0.3, -7.0], [0.3, -1.0]]
        speed: [[0.0, 1.5], [3.0, 1.5], [5.0, 0.0]]
    truth: stops
expectations:
  - planner: multi
    collided: false
    reached_goal: true
  - planner: conservative
    collided: false
    reached_goal: true
  - planner: most_likely
    truth: {cross: stops}
    collided: false
  - planner: most_likely
    truth: {cross: passes}
    collided: true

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
