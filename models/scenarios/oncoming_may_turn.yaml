# At the intersection an oncoming car either goes straight on or turns left across the ego's
# lane into the south arm (lane x = -0.3, driving -y). Both arrive at the junction around 5 s.
name: oncoming_may_turn
description: An oncoming car may turn left across the ego's path or go straight on.
scene: intersection
duration: 14.0
ego:
  path: [[-8.0, -0.3], [12.0, -0.3]]
  speed: 1.5
  goal: 18.0
  limits: {v_max: 2.5, a_min: -3.0, a_max: 1.5, j_min: -10.0, j_max: 10.0}
  weights: {v_ref: 2.0}
agents:
  - name: oncoming
    type: car
    size: [0.58, 0.31]
    futures:
      - name: straight
        probability: 0.6
        path: [[6.0, 0.3], [-12.0, 0.3]]
        speed: 1.2
      - name: turns_left
        probability: 0.4
        path: [[6.0, 0.3], [0.9, 0.3], [0.3, 0.15], [-0.1, -0.25], [-0.3, -0.9], [-0.3, -12.0]]
        speed: 1.2
    truth: turns_left
expectations:
  - planner: any
    truth: any
    collided: false
  - planner: multi
    truth: any
    reached_goal: true
