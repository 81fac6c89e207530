# The paper's example scene (appendix, k = 5 agents, m = 4 futures): pedestrian 'ped' (Fig. 1's,
# walks on or crosses and waits at the centre line) and oncoming car 'oncoming' (waits behind
# the parked car, or overtakes it through the ego's lane) have two futures each; the parked
# car, a car driving ahead of the ego and an oncoming car that passes early are certain.
name: fivk_agents
description: The paper's example scene - five agents, a pedestrian and an oncoming car with two futures each (four joint futures).
scene: street
duration: 20.0
ego:
  path: [[-10.0, -0.3], [16.0, -0.3]]
  speed: 2.5
  goal: 24.0
  limits: {v_max: 2.5, a_min: -3.0, a_max: 1.5, j_min: -10.0, j_max: 10.0}
  weights: {v_ref: 2.5}
††††††agents:
  - name: ped
    type: pedestrian
    size: [0.3, 0.3]
    futures:
      - name: walks_on
        probability: 0.8
        path: [[7.0, -0.85], [4.8, -0.85], [-12.0, -0.85]]
        speed: 0.45
      - naivations: models/README.md. tests/twin/car/car_config_test.cc checks this file
# against car.xml and that the calibration inverts the hardware.

calibration:
  speed_to_erpm_gain: 4614.0            # ERPM per m/s (F1TENTH vesc_ackermann default)
  speed_to_erpm_offset: 0.0             # ERPM
  steering_angle_to_servo_gain: -0.8355 # servo units per rad (negative: larger servo = right)
  steering_angle_to_servo_offset: 0.5304 # servo position that steers straight (F1TENTH trim)
  servo_min: 0.1804                     # = offset - 0.4189 * 0.8355 (full left)
  servo_max: 0.8804                     # here the linkage saturates
  steering_rate: 3.2           # rad/s, no-load servo slew rate

geometry:
  footprint_length: 0.58       # m, bumper to bumper
  footprint_width: 0.31        # m, outside of the tyres
  rear_axle_to_centre: 0.1651  # m, from the rear axle forward to the footprint centre
  track: 0.24                  # m, wheel centre to wheel centre across an axle
