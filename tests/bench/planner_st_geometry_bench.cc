// ST obstacles from agent trajectories, as the twin computes them every planning cycle.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "planner/geometry/speed_profile.h"
#include "planner/predict/st_geometry.h"

namespace ddp::planner {
namespace {

constexpr int kAgents = 16;
constexpr int kSteps = 50;
const Footprint kEgo{0.55, 0.3, 0.16};
const Footprint kCar{0.55, 0.3, 0.0};
const Footprint kPed{0.4, 0.4, 0.0};

// A curved 30 m ego path of 41 points.
Path EgoPath() {
  std::vector<Point2> pts;
  for (int i = 0; i <= 40; ++i) {
    const double x = 0.75 * i;
    pts.emplace_back(x, 3.0 * std::sin(x / 6.0));
  }
  return Path(pts);
}

struct Track {
  std::vector<TimedPose> poses;
  Footprint footprint;
  std::string name;
};

// Agent a under future f: pedestrians crossing at different places and paces, oncoming cars
// in the other lane, lead cars on the path, and traffic on roads that never meet the path;
// the futures change speeds and which pedestrians cross.
Track MakeTrack(const Path& ego, int a, int f) {
  const double pace = 0.6 + 0.1 * f;
  const double s = 2.0 + 1.7 * a;
  const Point2 at = ego.PointAt(s);
  const Eigen::Vector2d t = ego.TangentAt(s), n(-t.y(), t.x());
  Track tr{{}, kCar, "agent" + std::to_string(a)};
  std::vector<Point2> route;
  double speed = 1.0;
  switch (a % 4) {
    case 0:  // pedestrian crossing (or, in odd futures, walking along the kerb)
      tr.footprint = kPed;
      route = (f % 2 == 0) ? std::vector<Point2>{at - 3.0 * n, at + 3.0 * n}
                           : std::vector<Point2>{at - 1.5 * n, at - 1.5 * n + 5.0 * t};
      speed = 1.2 * pace;
      break;
    case 1:  // oncoming car in the other lane
      route = {at + 0.8 * n + 8.0 * t, at + 0.8 * n - 8.0 * t};
      speed = 2.0 * pace;
      break;
    case 2:  // lead car on the path
      route = {at, at + 10.0 * t};
      speed = 1.5 * pace;
      break;
    default:  // traffic on a parallel road far away
      route = {at + 15.0 * n, at + 15.0 * n + 10.0 * t};
      speed = 2.5 * pace;
      break;
  }
  tr.poses =
      SampleTrajectory(AgentMotion(Path(route), SpeedProfile::Constant(speed)), 0.0, 0.1, kSteps);
  return tr;
}

void Run(benchmark::State& state, int futures) {
  const Path ego = EgoPath();
  std::vector<Track> tracks;
  for (int f = 0; f < futures; ++f) {
    for (int a = 0; a < kAgents; ++a) tracks.push_back(MakeTrack(ego, a, f));
  }
  size_t obstacles = 0;
  for (auto _ : state) {
    obstacles = 0;
    for (const Track& tr : tracks) {
      auto obs = ObstaclesFromTrajectory(ego, kEgo, tr.poses, tr.footprint, 0.2, tr.name);
      obstacles += obs.size();
      benchmark::DoNotOptimize(obs);
    }
  }
  state.counters["trajectories"] = static_cast<double>(tracks.size());
  state.counters["obstacles"] = static_cast<double>(obstacles);
}

void BM_OneFuture(benchmark::State& state) { Run(state, 1); }
void BM_EightFutures(benchmark::State& state) { Run(state, 8); }

BENCHMARK(BM_OneFuture)->Name("st_geometry/agents16/steps50")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EightFutures)
    ->Name("st_geometry/agents16/futures8/steps50")
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace ddp::planner
