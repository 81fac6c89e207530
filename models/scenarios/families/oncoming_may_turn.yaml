# The family of models/scenarios/oncoming_may_turn.yaml (models/scenarios/README.md, "Scenario
# families"): the same scene with the agents' start, speed and timing, the prior and the ego's
# speed drawn per variant by `twin generate`. The expectations are relative, so they hold for
# every variant: multi never collides and reaches the goal, is not slower than conservative
# when the likely future comes true, and causes no collision under a deviating truth; betting
# on the likely future is safe when it comes true; conservative is safe.
name: oncoming_may_turn_family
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
  - planner: multi
    collided: false
    reached_goal: true
  - planner: multi
    truth: {oncoming: straight}
    time_to_goal_vs: {planner: conservative, at_most_ratio: 1.0}
  - planner: most_likely
    truth: {oncoming: straight}
    collided: false
  - planner: conservative
    collided: false
    reached_goal: true
  - planner: multi
    perturbation: {latency: 0.15, speed: 1.3}
    at_fault_collided: false
family:
  parameters:
    # where the oncoming car starts (both futures)
    - name: oncoming_start_x
      fields: ["agents[0].futures[*].path[0][0]"]
      min: 7.7
      max: 8.3
      step: 0.05
    # when the turning car stops across the ego's lane and drives on
    - name: turn_shift_s
      mode: offset
      fields: ["agents[0].futures[1].speed[*][0]"]
      min: -0.15
      max: 0.15
      step: 0.05
    # how likely the turn is (straight takes the rest)
    - name: turn_prior
      mode: prior
      fields: ["agents[0].futures[1].probability"]
      min: 0.2
      max: 0.4
      step: 0.05
    # the car crossing the intersection first
    - name: crossing_speed
      fields: ["agents[1].futures[0].speed"]
      min: 1.8
      max: 2.2
      step: 0.05
    - name: ego_speed
      fields: [ego.speed]
      min: 2.3
      max: 2.5
      step: 0.05
