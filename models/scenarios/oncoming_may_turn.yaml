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
