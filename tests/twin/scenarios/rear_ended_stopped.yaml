# A test scene (tests/twin/episode/episode_test.cc, tests/twin/cli/twin_cli_test.cc): the ego
# stands in its lane behind a parked car, and a car behind it drives on, on its script, into
# the ego's rear at 1.5 m/s. The ego collides and it is not its fault: it stood still.
name: rear_ended_stopped
description: A stopped ego is run into from behind by a scripted car.
scene: street
duration: 4.0
ego:
  path: [[0.0, -0.3], [14.0, -0.3]]
  speed: 0.0
  goal: 10.0
  limits: {v_max: 1.5, a_min: -3.0, a_max: 1.5, j_min: -10.0, j_max: 10.0}
  weights: {v_ref: 1.5}
agents:
  - name: parked
    type: car
    size: [0.58, 0.31]
    futures:
      - name: stays
        probability: 1.0
        path: [[1.0, -0.3], [1.1, -0.3]]
        speed: 0.0
  - name: follower
    type: car
    size: [0.58, 0.31]
    futures:
      - name: drives_on
        probability: 1.0
        path: [[-3.5, -0.3], [14.0, -0.3]]
        speed: 1.5
seed: 1
expectations:
  # every planner: hit, and not at fault (the contact with the parked car it is shoved into
  # is the follower's doing too)
  - collided: true
    at_fault_collided: false
  # robustness: the same under 0.1 s of actuation latency and a follower 20 % faster
  - perturbation: {latency: 0.1, speed: 1.2}
    collided: true
    at_fault_collided: false
