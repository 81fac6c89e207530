#pragma once

// The small pedestrian-crossing scenario the twin's tests drive (FORMATS.md §3 geometry:
// lane centre y = -0.3, crosswalk x ∈ [4.5, 5.5]). A pedestrian walks along the kerb
// (y = 0.75) and may turn at x = 5 to cross the ego's lane; it turns at t = 2 s, when the car,
// started at x = 0.9 at 1.5 m/s, is too close to stop or to pass first: a planner that ignores
// the crossing until it sees it cannot avoid it, one that hedges (slows early) can.

#include <string>

namespace ddp::twin::testing {

/// The scenario's YAML text with its name, duration (written with one decimal, e.g.
/// "duration: 4.0"), the pedestrian's truth and an optional description line.
inline std::string CrossingScenarioYaml(const std::string& name, const std::string& duration,
                                        const std::string& truth,
                                        const std::string& description = "") {
  return "name: " + name + "\n" +
         (description.empty() ? "" : "description: " + description + "\n") +
         "scene: street\n"
         "duration: " +
         duration + R"(
ego:
  path: [[0.9, -0.3], [14.0, -0.3]]
  speed: 1.5
  goal: 7.1
  limits: {v_max: 1.6, a_min: -3.0, a_max: 1.5, j_min: -10.0, j_max: 10.0}
  weights: {v_ref: 1.5}
agents:
  - name: ped
    type: pedestrian
    size: [0.3, 0.3]
    futures:
      - name: walks_on
        probability: 0.8
        path: [[3.0, 0.75], [12.0, 0.75]]
        speed: 1.0
      - name: crosses
        probability: 0.2
        path: [[3.0, 0.75], [5.0, 0.75], [5.0, -2.0]]
        speed: 1.0
    truth: )" +
         truth + "\n";
}

}  // namespace ddp::twin::testing
