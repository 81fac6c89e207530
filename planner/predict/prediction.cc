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

const PredictionParams& Validated(const PredictionParams& params) {
  Validate(params);
  return params;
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
  Validate(p.tracker);
  Validate(p.rate);
  Validate(p.band);
  Validate(p.gate);
}

double PositionSigma(const PredictionParams& p) {
  return std::hypot(p.observation_noise, p.model_error);
}

AgentBelief::AgentBelief(std::string agent, std::vector<Hypothesis> hypotheses,
                         PredictionParams params)
    : agent_(std::move(agent)),
      hypotheses_(std::move(hypotheses)),
      params_(Validated(params)),
      tracker_(params_.tracker, params_.observation_noise),
      gate_(params_.gate) {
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
    if (h.name == kCatchAll) {
      throw std::invalid_argument("agent " + agent_ + ": hypothesis name " + h.name +
                                  " is the catch-all's");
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
  phases_.reserve(hypotheses_.size());
  for (const Hypothesis& h : hypotheses_) phases_.emplace_back(h.motion);
  anchors_.resize(hypotheses_.size());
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
  if (observation.heading) RequireFinite(*observation.heading, "prediction observation heading");
  if (last_ && observation.t < last_->t) {
    throw std::invalid_argument("agent " + agent_ + ": observation at t=" +
                                std::to_string(observation.t) + " is older than the last one");
  }
  const Point2 z(observation.x, observation.y);
  if (!catch_all()) {
    // log-space: far-off observations would underflow every likelihood to 0 in linear space
    std::vector<double> log_w(hypotheses_.size());
    if (!tracker_.initialised()) {
      // no anchor yet: the script is all there is to compare with
      const double sigma = PositionSigma(params_);
      for (size_t i = 0; i < hypotheses_.size(); ++i) {
        const Pose2 pose = hypotheses_[i].motion.PoseAt(observation.t);
        const double d2 = (z - Point2(pose.x, pose.y)).squaredNorm();
        log_w[i] = std::log(probabilities_[i]) - d2 / (2.0 * sigma * sigma);
      }
    } else {
      // each hypothesis's one-cycle-ahead prediction from its anchor
      const double me2 = params_.model_error * params_.model_error;
      const Eigen::Matrix2d C =
          tracker_.InnovationCov(observation.t) + me2 * Eigen::Matrix2d::Identity();
      const Eigen::LDLT<Eigen::Matrix2d> solve(C);
      for (size_t i = 0; i < hypotheses_.size(); ++i) {
        const RouteAnchor& a = *anchors_[i];
        const Pose2 pose =
            hypotheses_[i].motion.PoseAtArc(ArcAfter(phases_[i], a, observation.t - a.t, a.rate));
        const Eigen::Vector2d d = z - Point2(pose.x, pose.y);
        log_w[i] = std::log(probabilities_[i]) - 0.5 * d.dot(solve.solve(d));
      }
    }
    const double log_max = *std::max_element(log_w.begin(), log_w.end());
    double sum = 0.0;
    for (size_t i = 0; i < hypotheses_.size(); ++i) {
      probabilities_[i] = std::exp(log_w[i] - log_max);
      sum += probabilities_[i];
    }
    for (double& p : probabilities_) p /= sum;
    FloorAndNormalise();
  }
  tracker_.Update(observation.t, z);
  std::vector<double> fit(hypotheses_.size());
  for (size_t i = 0; i < hypotheses_.size(); ++i) {
    anchors_[i] = Reanchor(phases_[i], anchors_[i], tracker_.state(), params_.rate);
    fit[i] = RouteFitStatistic(hypotheses_[i].motion.route(), tracker_.state(), params_.gate);
  }
  gate_.Step(fit);
  last_ = observation;
}

void AgentBelief::RequireFuture(int future) const {
  if (!last_) throw std::runtime_error("agent " + agent_ + " has not been observed yet");
  if (future < 0 || future >= FutureCount()) {
    throw std::out_of_range("agent " + agent_ + " has no future " + std::to_string(future));
  }
}

std::vector<TimedPose> AgentBelief::Predict(int future, double now, const Horizon& horizon) const {
  RequireFuture(future);
  if (future == FutureCount() - 1) {
    return CatchAllTrajectory(tracker_.state(), last_->heading, params_.rate.min_speed, now,
                              horizon);
  }
  return HypothesisTrajectory(phases_[future], *anchors_[future], now, horizon);
}

RouteBand AgentBelief::Band(int future, double now, const Horizon& horizon) const {
  RequireFuture(future);
  if (future == FutureCount() - 1) {
    return CatchAllBand(tracker_.state(), last_->heading, params_.rate.min_speed, now, horizon,
                        params_.band);
  }
  return HypothesisBand(phases_[future], *anchors_[future], now, horizon, params_.band);
}

std::vector<int> AgentBelief::Futures() const {
  if (catch_all()) return {FutureCount() - 1};
  std::vector<int> all(hypotheses_.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return all;
}

const std::string& AgentBelief::FutureName(int future) const {
  if (future < 0 || future >= FutureCount()) {
    throw std::out_of_range("agent " + agent_ + " has no future " + std::to_string(future));
  }
  return future == FutureCount() - 1 ? catch_all_name_ : hypotheses_[future].name;
}

double AgentBelief::FutureProbability(int future) const {
  if (future < 0 || future >= FutureCount()) {
    throw std::out_of_range("agent " + agent_ + " has no future " + std::to_string(future));
  }
  if (future == FutureCount() - 1) return catch_all() ? 1.0 : 0.0;
  return catch_all() ? 0.0 : probabilities_[future];
}

bool AgentBelief::Uncertain() const {
  return !catch_all() && std::count_if(probabilities_.begin(), probabilities_.end(),
                       [&](double p) { return p >= params_.min_probability; }) >= 2;
}

int AgentBelief::MostProbable() const {
  return static_cast<int>(std::max_element(probabilities_.begin(), probabilities_.end()) -
                          probabilities_.begin());
}

double AgentBelief::StepVariance(double dt) const {
  const double me2 = params_.model_error * params_.model_error;
  return 0.5 * tracker_.InnovationCov(tracker_.state().t + dt).trace() + me2;
}

double AgentBelief::EvidenceTime(const std::vector<TimedPose>& on_a, int b, double now, double dt,
                                 double variance) const {
  const double threshold = 0.5 * params_.separation_sigmas * params_.separation_sigmas;
  const PhaseProfile& profile = phases_[b];
  const Path& route = hypotheses_[b].motion.route();
  // b's anchor as Update would make it with the agent where a puts it
  RouteAnchor sim = *anchors_[b];
  const auto reanchor = [&](const Pose2& at, double t) {
    const double guess = sim.phase + sim.rate * (t - sim.t);
    sim.s = route.Project(Point2(at.x, at.y)).s;
    const PhaseInterval range =
        PhaseWindow(profile, sim.s, std::sqrt(sim.along_var), params_.rate);
    sim.phase = std::clamp(guess, range.lo, range.hi);
    sim.t = t;
  };
  reanchor(on_a[0].pose, now);
  double evidence = 0.0;
  for (size_t k = 0; k + 1 < on_a.size(); ++k) {
    const Pose2 predicted =
        hypotheses_[b].motion.PoseAtArc(ArcAfter(profile, sim, dt, sim.rate));
    const Pose2& seen = on_a[k + 1].pose;
    evidence += (std::pow(seen.x - predicted.x, 2) + std::pow(seen.y - predicted.y, 2)) /
                (2.0 * variance);
    // the observation at step k + 1 is the one that tips it
    if (evidence >= threshold) return static_cast<double>(k + 1) * dt;
    reanchor(seen, now + static_cast<double>(k + 1) * dt);
  }
  return std::numeric_limits<double>::infinity();
}

double AgentBelief::RevealTime(double now, const Horizon& horizon) const {
  std::vector<int> in_play;
  std::vector<std::vector<TimedPose>> predicted;
  for (size_t i = 0; i < hypotheses_.size(); ++i) {
    if (probabilities_[i] >= params_.min_probability) {
      in_play.push_back(static_cast<int>(i));
      predicted.push_back(Predict(static_cast<int>(i), now, horizon));
    }
  }
  if (catch_all() || in_play.size() < 2) return 0.0;
  const double variance = StepVariance(horizon.dt);
  double first = std::numeric_limits<double>::infinity();
  for (size_t a = 0; a < in_play.size(); ++a) {
    for (size_t b = a + 1; b < in_play.size(); ++b) {
      // revealed once the observations tell either truth from the other
      const double pair =
          std::max(EvidenceTime(predicted[a], in_play[b], now, horizon.dt, variance),
                   EvidenceTime(predicted[b], in_play[a], now, horizon.dt, variance));
      first = std::min(first, pair);
    }
  }
  return first + params_.reaction_time;
}

std::vector<JointFuture> JointFutures(const std::vector<AgentBelief>& beliefs) {
  if (beliefs.empty()) return {{"no_agents", 1.0, {}}};
  std::vector<std::vector<int>> in_force;
  in_force.reserve(beliefs.size());
  for (const AgentBelief& b : beliefs) in_force.push_back(b.Futures());
  std::vector<JointFuture> futures;
  std::vector<size_t> choice(beliefs.size(), 0);
  while (true) {
    JointFuture f;
    for (size_t a = 0; a < beliefs.size(); ++a) {
      const int future = in_force[a][choice[a]];
      f.hypotheses.push_back(future);
      if (a > 0) f.name += ",";
      f.name += beliefs[a].agent() + "=" + beliefs[a].FutureName(future);
      f.probability *= beliefs[a].FutureProbability(future);
    }
    futures.push_back(std::move(f));
    // odometer increment, last agent fastest
    int a = static_cast<int>(beliefs.size()) - 1;
    while (a >= 0 && ++choice[a] == in_force[a].size()) {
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
