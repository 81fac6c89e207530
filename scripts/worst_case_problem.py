#!/usr/bin/env python3
"""Problems at the size limits of planner/core/input_limits.h, for the README's measured
worst case of `plan` (time and peak memory with /usr/bin/time -v).

  python3 scripts/worst_case_problem.py KIND FUTURES STEPS > problem.json

KIND:
  frogger  every future holds its share of the 10,000 obstacles (kMaxObstaclesTotal, at most
           1,000 per future) as narrow crossings on the ego's 2 m/s line, each passable on
           both sides, so every future hits the basin cap and the node budget, and pairing
           forms thousands of problems; plus one band at the sample limit (2,000) per future.
  conflict frogger, and the futures disagree early (even ones must yield before 3 m by
           2.5 s, odd ones be past 4.5 m by 3 s, as in the paper's appendix example): no
           problem is feasible at the reveal step, so every one is bisected below it.
  long     the same count of obstacles, each from its crossing to the end of the horizon:
           every one constrains every later step (the most samples and the largest corridors)
           and the futures conflict before the reveal, so the decision step is bisected with
           QPs of the full size.
FUTURES x STEPS must stay within kMaxFutureSteps (16,000), e.g. 16 1000 or 64 250.
"""
import json
import sys

MAX_OBSTACLES_TOTAL = 10000
MAX_OBSTACLES_PER_FUTURE = 1000
MAX_SAMPLES_PER_BAND = 2000


def main():
    kind, m, n = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    dt = 0.1
    horizon = n * dt
    per = min(MAX_OBSTACLES_PER_FUTURE, MAX_OBSTACLES_TOTAL // m)
    futures = []
    for i in range(m):
        obs = []
        if kind in ("frogger", "conflict"):
            if kind == "conflict":
                obs.append({"agent": "red", "t0": 2.5, "t1": 5.0, "s_lo": 3.0, "s_hi": 12.0}
                           if i % 2 == 0 else
                           {"agent": "blue", "t0": 3.0, "t1": 5.0, "s_lo": -1.0, "s_hi": 4.5})
            for k in range(per - 1 - (kind == "conflict")):
                t = 0.5 + (horizon - 1.0) * k / per + 0.01 * i
                s = 1.0 + 2.0 * t  # on the 2 m/s line: both sides reachable
                obs.append({"agent": f"p{k}", "t0": t, "t1": t + 0.05, "s_lo": s, "s_hi": s + 0.05})
            band = [[horizon * j / MAX_SAMPLES_PER_BAND, 300.0 + 0.01 * j, 300.5 + 0.01 * j]
                    for j in range(MAX_SAMPLES_PER_BAND)]
            obs.append({"agent": "band", "samples": band})
        elif kind == "long":
            for k in range(per):
                t = 0.5 + (k * 0.6) % (0.9 * horizon) + 0.001 * i
                s = 1.0 + 2.0 * t
                obs.append({"agent": f"l{k}", "t0": t, "t1": horizon, "s_lo": s, "s_hi": s + 0.05})
        else:
            sys.exit(f"unknown kind {kind}: frogger, conflict or long")
        futures.append({"name": f"f{i}", "probability": 1.0 / m, "obstacles": obs})
    problem = {
        "dt": dt, "steps": n, "ego": {"s": 0.0, "v": 2.0, "a": 0.0},
        "limits": {"v_max": 3.0, "a_min": -3.0, "a_max": 2.0, "j_min": -10.0, "j_max": 10.0},
        "decision": {"mode": "search", "reveal_time": horizon / 2}, "futures": futures}
    json.dump(problem, sys.stdout)


if __name__ == "__main__":
    main()
