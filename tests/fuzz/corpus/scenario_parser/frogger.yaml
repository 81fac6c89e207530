# Frogger: six pedestrians cross the street one after another, alternating directions, at
# staggered times (standing still until they set off: speed [[t0, 0], [t0 + 0.5, 1.0]]). One
# of them, at the crosswalk, may instead stop at the kerb. The ego has to time its way through
# the gaps.
name: frogger
description: Many pedestrians cross the street at staggered times; one may stop at the kerb.
scene: street
duration: 22.0
ego:
  path: [[-8.0, -0.3], [22.0, -0.3]]
  speed: 1.5
  goal: 28.0
  limits: {v_max: 2.5, a_min: -3.0, a_max: 1.5, j_min: -10.0, j_max: 10.0}
  weights: {v_ref: 2.0}
agents:
  - name: p1
    type: pedestrian
    size: [0.3, 0.3]
    futures:
      - name: crosses
        path: [[-2.0, 1.8], [-2.0, -1.8]]
        speed: [[3.0, 0.0], [3.5, 1.0]]
  - name: p2
    type: pedestrian
    size: [0.3, 0.3]
    futures:
      - name: crosses
        probability: 0.6
        path: [[5.0, -1.8], [5.0, 1.8]]
        speed: [[5.0, 0.0], [5.5, 1.0]]
      - name: waits
        probability: 0.4
        path: [[5.0, -1.8], [5.0, -0.8]]
        speed: [[5.0, 0.0], [5.5, 1.0]]
    truth: crosses
  - name: p3
    type: pedestrian
    size: [0.3, 0.3]
    futures:
      - name: crosses
        path: [[9.0, 1.8], [9.0, -1.8]]
        speed: [[6.5, 0.0], [7.0, 1.0]]
  - name: p4
    type: pedestrian
    size: [0.3, 0.3]
    futures:
      - name: crosses
        path: [[12.0, -1.8], [12.0, 1.8]]
        speed: [[8.0, 0.0], [8.5, 1.0]]
  - name: p5
    type: pedestrian
    size: [0.3, 0.3]
    futures:
      - name: crosses
        path: [[15.0, 1.8], [15.0, -1.8]]
        speed: [[9.5, 0.0], [10.0, 1.0]]
  - name: p6
    type: pedestrian
    size: [0.3, 0.3]
    futures:
      - name: crosses
        path: [[18.0, -1.8], [18.0, 1.8]]
        speed: [[11.0, 0.0], [11.5, 1.0]]
expectations:
  # many agents, every planner safe: the scene exercises basins, futures and pairing
  - planner: any
    collided: false
  - planner: multi
    reached_goal: true
