# k = 5 agents on the street, two of them uncertain (two futures each), so m = 4 joint
# futures: a pedestrian who may cross, and an oncoming car that either waits behind a parked
# car or overtakes it through the ego's lane. The parked car and two walkers on the sidewalks
# are certain.
name: five_agents
description: Five agents, two with two futures each (four joint futures).
scene: street
duration: 18.0
ego:
  path: [[-10.1, -0.3], [14.0, -0.3]]
  speed: 2.5
  goal: 22.0
  limits: {v_max: 2.5, a_min: -3.0, a_max: 1.5, j_min: -10.0, j_max: 10.0}
  weights: {v_ref: 2.5}
agents:
  - name: ped
    type: pedestrian
    size: [0.3, 0.3]
    futures:
      - name: walks_on
        probability: 0.7
        path: [[2.0, 1.2], [14.0, 1.2]]
        speed: 0.8
      - name: crosses
        probability: 0.3
        path: [[2.0, 1.2], [5.5, 1.2], [6.0, 0.7], [6.0, -2.0]]
        speed: 0.8
    truth: crosses
  - name: oncoming
    type: car
    size: [0.58, 0.31]
    futures:
      - name: waits_behind
        probability: 0.5
        path: [[18.0, 0.3], [10.0, 0.3]]
        speed: [[0.0, 1.5], [3.0, 1.5], [5.0, 0.0]]
      - name: overtakes
        probability: 0.5
        path: [[18.0, 0.3], [10.6, 0.3], [9.8, -0.05], [8.2, -0.05], [7.4, 0.3], [-12.0, 0.3]]
        speed: 1.5
    truth: overtakes
  - name: parked
    type: car
    size: [0.58, 0.31]
    futures:
      - name: parked
        path: [[9.0, 0.3], [8.0, 0.3]]
        speed: 0.0
  - name: walker_south
    type: pedestrian
    size: [0.3, 0.3]
    futures:
      - name: strolls
        path: [[-4.0, -1.2], [16.0, -1.2]]
        speed: 0.6
  - name: walker_north
    type: pedestrian
    size: [0.3, 0.3]
    futures:
      - name: strolls
        path: [[12.0, 1.5], [-8.0, 1.5]]
        speed: 0.9
expectations:
  # many agents, every planner safe: the scene exercises basins, futures and pairing
  - planner: any
    collided: false
  - planner: multi
    reached_goal: true
