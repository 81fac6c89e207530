#include "planner/predict/prediction.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "planner/core/finite.h"
#include "planner/core/problem_validation.h"

namespace ddp::planner {
namespace {

void RequireValid(const Horizon& horizon) {
  if (!std::isfinite(horizon.dt) || horizon.dt <= 0.0) {
    throw std::invalid_argument("prediction horizon dt must be positive");
  }
  if (horizon.steps < 0) throw std::invalid_argument("prediction horizon steps must be >= 0");
}

}  // namespace

void Validate(const PredictionParams& p) {
  RequireFinite(p.observation_noise, "prediction observation_noise");
  RequireFinite(p.model_error, "prediction model_error");
  RequireFinite(p.probability_floor, "prediction probability_floor");
  RequireFinite(p.separation_sigmas, "prediction separation_sigmas");
  RequireFinite(p.reaction_time, "prediction reaction_time");
  RequireFinite(p.min_probability, "prediction min_probability");
  if (p.observation_noise < 0.0) {
    throw std::invalid_argument("prediction observation_noise must be >= 0");
  }
  if (p.model_error < 0.0) throw std::invalid_argument("prediction model_error must be >= 0");
  if (p.observation_noise == 0.0 && p.model_error == 0.0) {
    throw std::invalid_argument(
        "prediction observation_noise and model_error are both 0: the likelihood needs a σ");
  }
  if (p.probability_floor <= 0.0 || p.probability_floor > 0.01) {
    throw std::invalid_argument("prediction probability_floor must lie in (0, 0.01]");
  }
  if (p.separation_sigmas <= 0.0) {
    throw std::invalid_argument("prediction separation_sigmas must be positive");
  }
  if (p.reaction_time < 0.0) throw std::invalid_argument("prediction reaction_time must be >= 0");
  if (p.min_probability < 0.0 || p.min_probability >= 1.0) {
    throw std::invalid_argument("prediction min_probability must lie in [0, 1)");
  }
}

double PositionSigma(const PredictionParams& p) {
  return std::hypot(p.observation_noise, p.model_error);
}

std::vector<TimedPose> PredictAlongRoute(const AgentMotion& motion,
                                         const AgentObservation& observation, double now,
                                         const Horizon& horizon) {
  RequireValid(horizon);
  if (!(now >= observation.t)) {
    throw std::invalid_argument("prediction now must not be before the observation time");
  }
  const Path& route = motion.route();
  // where the agent really is along this route, whatever its script said for this time
  const double s_observed = route.Project(Point2(observation.x, observation.y)).s;
  std::vector<TimedPose> poses;
  poses.reserve(horizon.steps + 1);
  for (int k = 0; k <= horizon.steps; ++k) {
    const double t = k * horizon.dt;
    const double s = s_observed + motion.speed().Distance(observation.t, now + t);
    poses.push_back({t, motion.PoseAtArc(std::min(s, route.length()))});
  }
  return poses;
}

AgentBelief::AgentBelief(std::string agent, std::vector<Hypothesis> hypotheses,
                         PredictionParams params)
    : agent_(std::move(agent)), hypotheses_(std::move(hypotheses)), params_(params) {
  Validate(params_);
  if (hypotheses_.empty()) {
    throw std::invalid_argument("agent " + agent_ + " needs at least one hypothesis");
  }
  double sum = 0.0;
  for (size_t i = 0; i < hypotheses_.size(); ++i) {
    const Hypothesis& h = hypotheses_[i];
    if (!std::isfinite(h.prior) || h.prior < 0.0) {
      throw std::invalid_argument("agent " + agent_ + " hypothesis " + h.name +
                                  ": prior must be finite and >= 0");
    }
    for (size_t j = 0; j < i; ++j) {
      if (hypotheses_[j].name == h.name) {
        throw std::invalid_argument("agent " + agent_ + ": hypothesis name " + h.name +
                                    " is used twice");
      }
    }
    sum += h.prior;
  }
  if (std::abs(sum - 1.0) > kProbabilitySumTolerance) {
    throw std::invalid_argument("agent " + agent_ + ": hypothesis priors sum to " +
                                std::to_string(sum) + ", not 1");
  }
  probabilities_.reserve(hypotheses_.size());
  for (const Hypothesis& h : hypotheses_) probabilities_.push_back(h.prior / sum);
  FloorAndNormalise();
}

void AgentBelief::FloorAndNormalise() {
  double sum = 0.0;
  for (double& p : probabilities_) {
    p = std::max(p, params_.probability_floor);
    sum += p;
  }
  for (double& p : probabilities_) p /= sum;
}

void AgentBelief::Update(const AgentObservation& observation) {
  RequireFinite(observation.t, "prediction observation t");
  RequireFinite(observation.x, "prediction observation x");
  RequireFinite(observation.y, "prediction observation y");
  RequireFinite(observation.speed, "prediction observation speed");
  if (last_ && observation.t < last_->t) {
    throw std::invalid_argument("agent " + agent_ + ": observation at t=" +
                                std::to_string(observation.t) + " is older than the last one");
  }
  const double sigma = PositionSigma(params_);
  const Point2 z(observation.x, observation.y);
  // log-space: far-off observations would underflow every likelihood to 0 in linear space
  std::vector<double> log_w(hypotheses_.size());
  for (size_t i = 0; i < hypotheses_.size(); ++i) {
    const Pose2 pose = hypotheses_[i].motion.PoseAt(observation.t);
    const double d2 = (z - Point2(pose.x, pose.y)).squaredNorm();
    log_w[i] = std::log(probabilities_[i]) - d2 / (2.0 * sigma * sigma);
  }
  const double log_max = *std::max_element(log_w.begin(), log_w.end());
  double sum = 0.0;
  for (size_t i = 0; i < hypotheses_.size(); ++i) {
    probabilities_[i] = std::exp(log_w[i] - log_max);
    sum += probabilities_[i];
  }
  for (double& p : probabilities_) p /= sum;
  FloorAndNormalise();
  last_ = observation;
}

std::vector<TimedPose> AgentBelief::Predict(int hypothesis, double now,
                                            const Horizon& horizon) const {
  if (!last_) throw std::runtime_error("agent " + agent_ + " has not been observed yet");
  if (hypothesis < 0 || hypothesis >= static_cast<int>(hypotheses_.size())) {
    throw std::out_of_range("agent " + agent_ + " has no hypothesis " + std::to_string(hypothesis));
  }
  return PredictAlongRoute(hypotheses_[hypothesis].motion, *last_, now, horizon);
}

bool AgentBelief::Uncertain() const {
  return std::count_if(probabilities_.begin(), probabilities_.end(),
                       [&](double p) { return p >= params_.min_probability; }) >= 2;
}

int AgentBelief::MostProbable() const {
  return static_cast<int>(std::max_element(probabilities_.begin(), probabilities_.end()) -
                          probabilities_.begin());
}

double AgentBelief::RevealTime(double now, const Horizon& horizon) const {
  std::vector<std::vector<TimedPose>> predicted;
  for (size_t i = 0; i < hypotheses_.size(); ++i) {
    if (probabilities_[i] >= params_.min_probability) {
      predicted.push_back(Predict(static_cast<int>(i), now, horizon));
    }
  }
  if (predicted.size() < 2) return 0.0;
  const double threshold = params_.separation_sigmas * PositionSigma(params_);
  double previous = 0.0;
  for (int k = 0; k <= horizon.steps; ++k) {
    // the widest pairwise gap: the first pair to separate is the first to be revealed
    double widest = 0.0;
    for (size_t a = 0; a < predicted.size(); ++a) {
      for (size_t b = a + 1; b < predicted.size(); ++b) {
        const Pose2& pa = predicted[a][k].pose;
        const Pose2& pb = predicted[b][k].pose;
        widest = std::max(widest, std::hypot(pa.x - pb.x, pa.y - pb.y));
      }
    }
    if (widest > threshold) {
      if (k == 0) return 0.0;
      const double fraction = (threshold - previous) / (widest - previous);
      return (k - 1 + fraction) * horizon.dt + params_.reaction_time;
    }
    previous = widest;
  }
  return std::numeric_limits<double>::infinity();
}

std::vector<JointFuture> JointFutures(const std::vector<AgentBelief>& beliefs) {
  if (beliefs.empty()) return {{"no_agents", 1.0, {}}};
  std::vector<JointFuture> futures;
  std::vector<int> choice(beliefs.size(), 0);
  while (true) {
    JointFuture f;
    f.hypotheses = choice;
    for (size_t a = 0; a < beliefs.size(); ++a) {
      if (a > 0) f.name += ",";
      f.name += beliefs[a].agent() + "=" + beliefs[a].hypotheses()[choice[a]].name;
      f.probability *= beliefs[a].probabilities()[choice[a]];
    }
    futures.push_back(std::move(f));
    // odometer increment, last agent fastest
    int a = static_cast<int>(beliefs.size()) - 1;
    while (a >= 0 && ++choice[a] == static_cast<int>(beliefs[a].hypotheses().size())) {
      choice[a] = 0;
      --a;
    }
    if (a < 0) break;
  }
  return futures;
}

double JointRevealTime(const std::vector<AgentBelief>& beliefs, double now,
                       const Horizon& horizon) {
  bool any_uncertain = false;
  double earliest = std::numeric_limits<double>::infinity();
  for (const AgentBelief& belief : beliefs) {
    if (!belief.Uncertain()) continue;
    any_uncertain = true;
    earliest = std::min(earliest, belief.RevealTime(now, horizon));
  }
  return any_uncertain ? earliest : 0.0;
}

}  // namespace ddp::planner
