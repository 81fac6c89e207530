#include "twin/clip/area_of_interest.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ddp::twin {

namespace {

// sample spacing: 0.1 s of an agent's script, 0.1 m of the ego path (a box of points is
// within a sample's travel of the continuous one, well inside the margin)
constexpr double kStepS = 0.1;
constexpr double kStepM = 0.1;

}  // namespace

std::array<double, 4> AreaOfInterest(const Scenario& scenario, double margin_m) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::array<double, 4> box = {kInf, kInf, -kInf, -kInf};
  const auto add = [&box](double x, double y) {
    box = {std::min(box[0], x), std::min(box[1], y), std::max(box[2], x), std::max(box[3], y)};
  };
  const planner::Path& path = scenario.ego.path;
  const double goal = std::min(scenario.ego.goal, path.length());
  const int ego_samples = static_cast<int>(std::ceil(goal / kStepM));
  for (int i = 0; i <= ego_samples; ++i) {
    const planner::Point2 p = path.PointAt(std::min(goal, i * kStepM));
    add(p.x(), p.y());
  }
  const int agent_samples = static_cast<int>(std::ceil(scenario.duration / kStepS));
  for (const ScenarioAgent& agent : scenario.agents) {
    for (const AgentFuture& future : agent.futures) {
      const planner::AgentMotion motion = future.Motion();
      for (int i = 0; i <= agent_samples; ++i) {
        const planner::Pose2 pose = motion.PoseAt(std::min(scenario.duration, i * kStepS));
        add(pose.x, pose.y);
      }
    }
  }
  return {box[0] - margin_m, box[1] - margin_m, box[2] + margin_m, box[3] + margin_m};
}

void FrameScenario(const Scenario& scenario, render::ClipOptions* clip) {
  clip->render.camera_params.top_area = AreaOfInterest(scenario);
}

}  // namespace ddp::twin
