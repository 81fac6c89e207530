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
  actuation_latency_s: 0.1              # s, command to motion (speed step on the stand, models/README.md)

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
  firmware: "6.05"             # VESC firmware release the emulator speaks (3.60 to 7.00)

geometry:
  footprint_length: 0.58       # m, bumper to bumper
  footprint_width: 0.31        # m, outside of the tyres
  rear_axle_to_centre: 0.1651  # m, from the rear axle forward to the footprint centre
  track: 0.24                  # m, wheel centre to wheel centre across an axle
  world_scale: 0.1             # a 1/10 model: the twin draws its agents to this scale (a pedestrian 0.17 m tall)
