# The paper's Fig. 1: a pedestrian walks along the kerb and may turn to cross in front of the
# car at the crosswalk. At constant speed the car would meet a crossing pedestrian at x ≈ 5
# about 8.7 s in; the two futures separate when the pedestrian reaches x = 4.5 (t ≈ 6.4 s).
name: pedestrian_may_cross
description: A pedestrian walks along the kerb and may turn to cross in front of the car.
scene: street
duration: 14.0
ego:
  path: [[-8.0, -0.3], [12.0, -0.3]]
  speed: 1.5
  goal: 18.0
  limits: {v_max: 2.5, a_min: -3.0, a_max: 1.5, j_min: -10.0, j_max: 10.0}
  weights: {v_ref: 2.0}
agents:
  - name: ped
    type: pedestrian
    size: [0.3, 0.3]
    futures:
      - name: walks_on
        probability: 0.8
        path: [[0.0, 1.2], [6.0, 1.2], [12.0, 1.2]]
        speed: 0.7
      - name: crosses
        probability: 0.2
        path: [[0.0, 1.2], [4.5, 1.2], [5.0, 0.7], [5.0, -2.0]]
        speed: 0.7
    truth: crosses
observation_noise: {position: 0.02, heading: 0.02}
seed: 1
expectations:
  - planner: any
    truth: any
    collided: false
  - planner: multi
    truth: any
    reached_goal: true
