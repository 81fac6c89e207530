#pragma once

/// @file
/// Prediction of traffic agents from observations only: each agent carries hypotheses (the
/// scenario's futures, as a map would give lanes), a Bayesian belief over them, predicted
/// trajectories from "now" under each, and the time at which observations will tell the
/// hypotheses apart (README "Two choices the paper leaves open"). The joint futures of all
/// agents are the product of the per-agent hypotheses (FORMATS.md §3).

#include <optional>
#include <string>
#include <vector>

#include "planner/core/limits.h"
#include "planner/geometry/agent_motion.h"
#include "planner/geometry/timed_pose.h"

namespace ddp::planner {

/// One possible behaviour of an agent: a route that starts at the agent's start and a speed
/// profile over time since the start of the run.
struct Hypothesis {
  std::string name;
  double prior = 1.0;
  AgentMotion motion;
};

/// What the twin (or a perception stack) sees of an agent at time t (s since the run start).
/// `speed` is carried for consumers; the belief update uses the position only, like the
/// reveal-time rule, so the two agree on what is observable.
struct AgentObservation {
  double t = 0.0;
  double x = 0.0;
  double y = 0.0;
  double speed = 0.0;
};

/// Tuning of the belief update and of the reveal time.
struct PredictionParams {
  /// Standard deviation of the observed position (m); 0 for a noise-free twin.
  double observation_noise = 0.0;
  /// Floor for what the hypotheses themselves get wrong (m): tracking jitter, timing slop.
  /// The likelihood's σ is sqrt(observation_noise² + model_error²) (independent errors).
  double model_error = 0.05;
  /// No posterior drops below this (then renormalised): log-space updates cannot underflow,
  /// and a hypothesis that once looked wrong can still come back.
  double probability_floor = 1e-9;
  /// Hypotheses count as told apart once their predicted positions differ by this many σ.
  double separation_sigmas = 3.0;
  /// Added to the separation time: one planning cycle to observe and react (s).
  double reaction_time = 0.1;
  /// Hypotheses below this posterior no longer count for the reveal time.
  double min_probability = 1e-3;
};

/// Throws std::invalid_argument naming the field: non-finite values, negative noise or
/// model error, both zero (σ would be 0), probability_floor outside (0, 0.01],
/// separation_sigmas ≤ 0, reaction_time < 0, min_probability outside [0, 1).
void Validate(const PredictionParams& params);

/// σ of the position likelihood: sqrt(observation_noise² + model_error²).
double PositionSigma(const PredictionParams& params);

/// Future poses under one hypothesis at now + k·dt, k = 0..N (t relative to now). The agent
/// may run late or early against its script, so the observed position is projected onto the
/// route for the current arc length; from there it advances by the speed profile evaluated
/// in run time (a scripted pause stays at its scripted time) and stops at the route's end.
/// `now` ≥ observation.t: the agent is first advanced from the observation to now.
std::vector<TimedPose> PredictAlongRoute(const AgentMotion& motion,
                                         const AgentObservation& observation, double now,
                                         const Horizon& horizon);

/// An agent's hypotheses and the posterior over them.
class AgentBelief final {
 public:
  /// Throws std::invalid_argument if there is no hypothesis, two share a name, a prior is
  /// negative or not finite, the priors do not sum to 1 within kProbabilitySumTolerance
  /// (planner/core/problem_validation.h), or `params` is invalid.
  /// Priors are normalised and floored like posteriors.
  AgentBelief(std::string agent, std::vector<Hypothesis> hypotheses, PredictionParams params = {});

  /// Bayes update p_i ∝ p_i · N(observed position; hypothesis i's position at t, σ²I),
  /// evaluated in log space, then floored at probability_floor and renormalised. While the
  /// hypotheses predict the same position the likelihoods are equal and nothing changes.
  /// Throws std::invalid_argument for a non-finite observation or one older than the last.
  void Update(const AgentObservation& observation);

  /// Predicted poses under hypothesis i from the last observation (see PredictAlongRoute).
  /// Throws std::runtime_error before the first observation, std::out_of_range for a bad i,
  /// std::invalid_argument if now is before the last observation.
  std::vector<TimedPose> Predict(int hypothesis, double now, const Horizon& horizon) const;

  /// Time from now until observations can tell this agent's hypotheses apart: the earliest
  /// time at which the predicted positions of two hypotheses (each with posterior ≥
  /// min_probability) are more than separation_sigmas·σ apart (linear between horizon
  /// samples), plus reaction_time. 0 if they are already that far apart at now, or if fewer
  /// than two hypotheses carry min_probability (nothing left to reveal); +infinity if they
  /// stay closer over the whole horizon. Same errors as Predict.
  double RevealTime(double now, const Horizon& horizon) const;

  /// Whether at least two hypotheses carry min_probability.
  bool Uncertain() const;
  /// Index of the most probable hypothesis (the first among equals).
  int MostProbable() const;

  const std::string& agent() const { return agent_; }
  const std::vector<Hypothesis>& hypotheses() const { return hypotheses_; }
  /// Posterior per hypothesis, in hypothesis order; sums to 1.
  const std::vector<double>& probabilities() const { return probabilities_; }
  const PredictionParams& params() const { return params_; }
  const std::optional<AgentObservation>& last_observation() const { return last_; }

 private:
  void FloorAndNormalise();

  std::string agent_;
  std::vector<Hypothesis> hypotheses_;
  PredictionParams params_;
  std::vector<double> probabilities_;
  std::optional<AgentObservation> last_;
};

/// One joint future of all agents: which hypothesis each follows and its probability.
struct JointFuture {
  std::string name;             ///< "agent=hypothesis" per agent, comma-separated, agent order
  double probability = 1.0;     ///< product of the agents' posteriors
  std::vector<int> hypotheses;  ///< per agent (in input order), the hypothesis index
};

/// The cartesian product of the agents' hypotheses (the last agent varies fastest); an agent
/// with one hypothesis is certain and multiplies by 1. No agents: one future "no_agents".
/// Probabilities sum to 1 because each agent's posterior does.
std::vector<JointFuture> JointFutures(const std::vector<AgentBelief>& beliefs);

/// Reveal time of the joint futures: the earliest RevealTime among the agents that are
/// still Uncertain(), since the first agent to reveal already splits the futures and the
/// trunk can be locked no further than that (README "Two choices the paper leaves open").
/// 0 if no agent is uncertain.
double JointRevealTime(const std::vector<AgentBelief>& beliefs, double now, const Horizon& horizon);

}  // namespace ddp::planner
