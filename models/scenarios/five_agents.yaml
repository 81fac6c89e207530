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
  # comes too late, and it collides or brakes at its limit (80 % of |a_min|, the report's P6:
  # with predictions re-anchored on the track it brakes at 2.42 m/s² under overtakes)
  - planner: most_likely
    truth: {ped: walks_on, oncoming: waits_behind}
    collided: false
  - planner: most_likely
    truth: {ped: crosses}
    any_of:
      - {collided: true}
      - {max_brake_decel_at_least_mps2: 2.4}
  # yielding to every future is safe too
  - planner: conservative
    collided: false
    reached_goal: true
  # robustness (README "Safe when the world is not one of the futures"): truths that deviate
  # from every hypothesis, with more actuation latency than the stack is calibrated for, and
  # noisier observations; multi never causes a collision
  - planner: multi
    perturbation: {latency: 0.15, speed: 1.3}
    at_fault_collided: false
  - planner: multi
    perturbation: {shift: 0.5, speed: 0.7}
    at_fault_collided: false
  - planner: multi
    perturbation: {shift: -0.5, noise: 3}
    at_fault_collided: false
