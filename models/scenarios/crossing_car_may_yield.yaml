# A car on the cross street (lane x = +0.3, driving +y) comes up from the south. It either
# passes the junction or brakes to stop before the ego's lane; the two are identical for the
# first 3 s, so the ego has to approach and wait long enough to see which (the paper's RC
# case). A passing car is in the ego's lane from about 4.2 s to 4.8 s, where a car holding
# 2.5 m/s from x = -10.1 would be; the futures separate at about 3.7 s. Stopping is the more
# likely future (0.7), so betting on it meets a passing car with no room left to brake.
name: crossing_car_may_yield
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
  - planner: conservative
    collided: false
    reached_goal: true
  - planner: most_likely
    truth: {cross: stops}
    collided: false
  # betting on the yield: when the car passes instead, it collides or (saved by the stack's
  # fail-safe stop, README "Latency and the fail-safe stop") brakes at its limit
  - planner: most_likely
    truth: {cross: passes}
    any_of:
      - {collided: true}
      - {max_brake_decel_at_least_mps2: 2.5}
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
