# The family of models/scenarios/pedestrian_may_cross.yaml (models/scenarios/README.md, "Scenario
# families"): the same scene with the agents' start, speed and timing, the prior and the ego's
# speed drawn per variant by `twin generate`. The expectations are relative, so they hold for
# every variant: multi never collides and reaches the goal, is not slower than conservative
# when the likely future comes true, and causes no collision under a deviating truth; betting
# on the likely future is safe when it comes true; conservative is safe.
name: pedestrian_may_cross_family
description: A pedestrian walks along the ego's kerb towards the car and may turn right to cross at the crosswalk.
scene: street
duration: 16.0
ego:
  path: [[-10.0, -0.3], [14.0, -0.3]]
  speed: 2.5
  goal: 21.5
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
observation_noise: {position: 0.02, heading: 0.02}
seed: 1
expectations:
  - planner: multi
    collided: false
    reached_goal: true
  - planner: multi
    truth: {ped: walks_on}
    time_to_goal_vs: {planner: conservative, at_most_ratio: 1.0}
  - planner: most_likely
    truth: {ped: walks_on}
    collided: false
  - planner: conservative
    collided: false
    reached_goal: true
  - planner: multi
    perturbation: {latency: 0.15, speed: 1.3}
    at_fault_collided: false
family:
  parameters:
    # where the pedestrian starts (both futures share the start): it reaches the crosswalk
    # up to 0.7 s sooner or later
    - name: ped_start_x
      fields: ["agents[0].futures[*].path[0][0]"]
      min: 6.7
      max: 7.3
      step: 0.05
    # its walking speed, in both futures (the crossing one's walking knots)
    - name: ped_speed
      fields: ["agents[0].futures[0].speed", "agents[0].futures[1].speed[0][1]",
               "agents[0].futures[1].speed[3][1]"]
      min: 0.42
      max: 0.48
      step: 0.01
    # when the crossing pedestrian stops at the centre line and walks on
    - name: pause_shift_s
      mode: offset
      fields: ["agents[0].futures[1].speed[*][0]"]
      min: -0.2
      max: 0.2
      step: 0.05
    # how likely the crossing is (walks_on takes the rest)
    - name: crosses_prior
      mode: prior
      fields: ["agents[0].futures[1].probability"]
      min: 0.1
      max: 0.35
      step: 0.05
    # the ego's speed when the run starts
    - name: ego_speed
      fields: [ego.speed]
      min: 2.2
      max: 2.5
      step: 0.05
