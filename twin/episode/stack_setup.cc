#include "twin/episode/stack_setup.h"

#include <utility>

#include "planner/geometry/path.h"

namespace ddp::twin {

planner::StackConfig MakeStackConfig(const Scenario& sc, const CarConfig& car,
                                     const EpisodeOptions& opt) {
  planner::StackConfig c(sc.ego.path);
  c.ego_footprint = {car.geometry.footprint_length, car.geometry.footprint_width,
                     car.geometry.rear_axle_to_centre};
  for (const ScenarioAgent& a : sc.agents) {
    planner::AgentModel model{a.name, {}, {a.length, a.width, 0.0}, a.margin};
    for (const AgentFuture& f : a.futures) {
      model.hypotheses.push_back({f.name, f.probability, f.Motion()});
    }
    c.agents.push_back(std::move(model));
  }
  c.limits = sc.ego.limits;
  c.weights = sc.ego.weights;
  c.planner = opt.planner;
  c.planner_options.solver = opt.solver;
  c.prediction = sc.prediction;
  c.prediction.observation_noise = sc.observation_noise.position;
  c.tracking.wheelbase = car.calibration.wheelbase;
  c.tracking.max_steering = car.calibration.max_steering_angle;
  c.rates = opt.rates;
  // the calibrated latency, whatever the emulated VESC is set to (a robustness level is a
  // world the stack does not know)
  c.actuation_latency = car.actuation_latency_s;
  const planner::Point2 p0 = sc.ego.path.PointAt(0.0);
  c.start.pose = {p0.x(), p0.y(), sc.ego.path.HeadingAt(0.0)};
  c.start.speed = sc.ego.speed;
  c.start.localised = true;
  return c;
}

}  // namespace ddp::twin
