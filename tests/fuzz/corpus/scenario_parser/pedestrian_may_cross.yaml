# The paper's Fig. 1: a jogger runs along the kerb and may turn to cross at the crosswalk
# (x = 4.8). The futures separate when it turns (t ≈ 4.3 s); a crossing jogger is in the
# ego's lane from about 4.9 s to 5.5 s, where a car holding 2.5 m/s would be. Betting on the
# likely future leaves too little room to stop once the turn is seen; the delayed-decision
# planner slows beforehand just enough that its 'crosses' branch can still stop.
name: pedestrian_may_cross
description: A pedestrian walks along the kerb and may turn to cross in front of the car.
scene: street
duration: 14.0
ego:
  path: [[-8.0, -0.3], [12.0, -0.3]]
  speed: 2.5
  goal: 18.0
  limits: {v_max: 2.5, a_min: -3.0, a_max: 1.5, j_min: -10.0, j_max: 10.0}
  weights: {v_ref: 2.5}
agents:
  - name: ped
    type: pedestrian
    size: [0.3, 0.3]
    futures:
      - name: walks_on
        probability: 0.8
        path: [[-0.4, 0.75], [4.8, 0.75], [12.0, 0.75]]
        speed: 1.2
      - name: crosses
        probability: 0.2
        path: [[-0.4, 0.75], [4.8, 0.75], [4.8, -2.0]]
        speed: 1.2
    truth: crosses
observation_noise: {position: 0.02, heading: 0.02}
seed: 1
expectations:
  # the delayed-decision planner serves both futures: never a collision, always the goal
  - planner: multi
    collided: false
    reached_goal: true
    max_time_to_goal_s: 9.0
  # yielding to every future is safe too (and never faster than multi, see README)
  - planner: conservative
    collided: false
    reached_goal: true
  # betting on the 80% future: fine when it comes true, a collision when the 20% does
  - planner: most_likely
    truth: {ped: walks_on}
    collided: false
  - planner: most_likely
    truth: {ped: crosses}
    collided: true
