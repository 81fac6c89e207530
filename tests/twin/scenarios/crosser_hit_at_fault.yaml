# A test scene (tests/twin/cli/twin_cli_test.cc): a pedestrian that may dart into the lane
# within the ego's stopping distance (2.5 m/s, 3 m/s², 0.1 s of latency: about 1.3 m), so no
# planner can stop or pass in time and the contact is the ego's fault (it is moving, and hits
# the pedestrian with its front). One expectation holds, one robustness expectation does not.
name: crosser_hit_at_fault
description: a pedestrian darts into the lane within the stopping distance; an expectation says the ego is not at fault.
scene: street
duration: 3.0
ego:
  path: [[0.9, -0.3], [14.0, -0.3]]
  speed: 2.5
  goal: 7.1
  limits: {v_max: 2.6, a_min: -3.0, a_max: 1.5, j_min: -10.0, j_max: 10.0}
  weights: {v_ref: 2.5}
agents:
  - name: ped
    type: pedestrian
    size: [0.3, 0.3]
    futures:
      - name: walks_on
        probability: 0.8
        path: [[2.5, 0.2], [12.0, 0.2]]
        speed: 1.0
      - name: crosses
        probability: 0.2
        path: [[2.5, 0.2], [2.5, -2.0]]
        speed: 1.5
    truth: crosses
expectations:
  # holds: betting on the likely future, most_likely drives into the crosser, its fault
  - planner: most_likely
    truth: {ped: crosses}
    at_fault_collided: true
  # fails: the same under 0.1 s more latency is still its fault
  - planner: most_likely
    truth: {ped: crosses}
    perturbation: {latency: 0.1}
    at_fault_collided: false
