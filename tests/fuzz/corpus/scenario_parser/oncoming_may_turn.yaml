# The paper's CARLA case: at the intersection an oncoming car either goes straight on or turns
# left across the ego's lane into the south arm (lane x = -0.3, driving -y). A turning car is
# in the ego's lane from about 4.8 s to 5.7 s, when a car holding 2.5 m/s from x = -13 would
# be there; the turn shows at about 4.6 s, too late to stop from full speed.
name: oncoming_may_turn
description: An oncoming car may turn left across the ego's path or go straight on.
scene: intersection
duration: 14.0
ego:
  path: [[-13.0, -0.3], [12.0, -0.3]]
  speed: 2.5
  goal: 22.0
  limits: {v_max: 2.5, a_min: -3.0, a_max: 1.5, j_min: -10.0, j_max: 10.0}
  weights: {v_ref: 2.5}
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
  - planner: multi
    collided: false
    reached_goal: true
  - planner: conservative
    collided: false
    reached_goal: true
  - planner: most_likely
    truth: {oncoming: straight}
    collided: false
  - planner: most_likely
    truth: {oncoming: turns_left}
    collided: true
