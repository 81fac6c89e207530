# The family of models/scenarios/crossing_car_may_yield.yaml (models/scenarios/README.md, "Scenario
# families"): the same scene with the agents' start, speed and timing, the prior and the ego's
# speed drawn per variant by `twin generate`. The expectations are relative, so they hold for
# every variant: multi never collides and reaches the goal, is not slower than conservative
# when the likely future comes true, and causes no collision under a deviating truth; betting
# on the likely future is safe when it comes true; conservative is safe.
name: crossing_car_may_yield_family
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
  - planner: multi
    truth: {cross: stops}
    time_to_goal_vs: {planner: conservative, at_most_ratio: 1.0}
  - planner: most_likely
    truth: {cross: stops}
    collided: false
  - planner: conservative
    collided: false
    reached_goal: true
  - planner: multi
    perturbation: {latency: 0.15, speed: 1.3}
    at_fault_collided: false
family:
  parameters:
    # where the crossing car starts (both futures): it reaches the junction up to 0.3 s
    # sooner or later
    - name: cross_start_y
      fields: ["agents[0].futures[*].path[0][1]"]
      min: -7.4
      max: -6.6
      step: 0.05
    # its speed while it drives on, in both futures
    - name: cross_speed
      fields: ["agents[0].futures[0].speed", "agents[0].futures[1].speed[0][1]",
               "agents[0].futures[1].speed[1][1]"]
      min: 1.4
      max: 1.6
      step: 0.02
    # when the yielding car starts and ends braking
    - name: yield_shift_s
      mode: offset
      fields: ["agents[0].futures[1].speed[1][0]", "agents[0].futures[1].speed[2][0]"]
      min: -0.3
      max: 0.3
      step: 0.05
    # how likely passing is (stops takes the rest)
    - name: passes_prior
      mode: prior
      fields: ["agents[0].futures[0].probability"]
      min: 0.2
      max: 0.45
      step: 0.05
    - name: ego_speed
      fields: [ego.speed]
      min: 2.2
      max: 2.5
      step: 0.05
