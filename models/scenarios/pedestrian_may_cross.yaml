# The paper's Fig. 1 at 1/10 scale. A pedestrian walks along the ego's own kerb (y = -0.85)
# towards the car at 0.45 m/s (1.4 m/s Froude-scaled) and may turn right at the crosswalk
# (x = 4.8, t = 4.9 s) to cross; a crossing pedestrian stops at the centre line for 3 s (the
# far lane is busy), so the ego's lane is blocked from about 5.1 s to 10 s: no easing off
# lets the car pass behind, the 'crosses' future needs a stop. The futures separate when it
# turns; a car holding 2.5 m/s is then about 1.2 m from the crossing, too close to stop.
name: pedestrian_may_cross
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
  # the delayed-decision planner: never a collision, always the goal, under every truth
  - planner: multi
    collided: false
    reached_goal: true
    min_clearance_m: 0.1
  # likely truth: it slows without stopping and is clearly sooner than conservative, which
  # brakes for the unlikely future every time
  - planner: multi
    truth: {ped: walks_on}
    min_speed_at_least_mps: 1.5
    time_to_goal_vs: {planner: conservative, at_most_ratio: 0.93}
  # unlikely truth: the lane stays blocked, so it stops - gently, having slowed beforehand
  - planner: multi
    truth: {ped: crosses}
    stopped: true
    max_brake_decel_at_most_mps2: 2.0
  # betting on the likely future: fine when it comes true; when it does not, the reveal
  # comes too late, and it collides or brakes at its limit
  - planner: most_likely
    truth: {ped: walks_on}
    collided: false
  - planner: most_likely
    truth: {ped: crosses}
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
