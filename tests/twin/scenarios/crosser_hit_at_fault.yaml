# A test scene (tests/twin/cli/twin_cli_test.cc): tests/twin/crossing_scenario.h's crossing
# pedestrian, with a robustness expectation that does not hold: betting on the likely future,
# most_likely drives into the crosser under 0.1 s of actuation latency, and that is its fault.
name: crosser_hit_at_fault
description: most_likely hits a crossing pedestrian under latency; the expectation says it does not.
scene: street
duration: 4.0
ego:
  path: [[0.9, -0.3], [14.0, -0.3]]
  speed: 1.5
  goal: 7.1
  limits: {v_max: 1.6, a_min: -3.0, a_max: 1.5, j_min: -10.0, j_max: 10.0}
  weights: {v_ref: 1.5}
agents:
  - name: ped
    type: pedestrian
    size: [0.3, 0.3]
    futures:
      - name: walks_on
        probability: 0.8
        path: [[3.0, 0.75], [12.0, 0.75]]
        speed: 1.0
      - name: crosses
        probability: 0.2
        path: [[3.0, 0.75], [5.0, 0.75], [5.0, -2.0]]
        speed: 1.0
    truth: crosses
expectations:
  # holds: unperturbed, multi hedges and is not hit
  - planner: multi
    truth: {ped: crosses}
    collided: false
  # fails: most_likely's collision under latency is its fault
  - planner: most_likely
    truth: {ped: crosses}
    perturbation: {latency: 0.1}
    at_fault_collided: false
