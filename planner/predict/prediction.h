#pragma once

/// @file
/// Prediction of traffic agents from observations only: each agent carries a tracker,
/// hypotheses (the scenario's futures, as a map would give lanes) re-anchored on it, a
/// Bayesian belief over them, predictions and uncertainty bands from the plan's time under
/// each, a catch-all future for an agent that fits none, and the time at which observations
/// will tell the hypotheses apart (README "Two choices the paper leaves open", "Prediction
/// that follows the observation"). The joint futures of all agents are the product of the
/// per-agent futures in force (FORMATS.md §3).

#include <optional>
#include <string>
#include <vector>

#include "planner/core/limits.h"
#include "planner/geometry/agent_motion.h"
#include "planner/geometry/phase_profile.h"
#include "planner/geometry/timed_pose.h"
#include "planner/predict/agent_tracker.h"
#include "planner/predict/fit_gate.h"
#include "planner/predict/route_anchor.h"
#include "planner/predict/route_band.h"

namespace ddp::planner {

/// One possible behaviour of an agent: a route that starts at the agent's start and a speed
/// profile over the script's time (read by phase, planner/geometry/phase_profile).
struct Hypothesis {
  std::string name;
  double prior = 1.0;
  AgentMotion motion;
};

/// What the twin (or a perception stack) sees of an agent at time t (s since the run start):
/// its position and, when the sensor gives one, its heading (rad). `speed` is the sensor's own
/// estimate, carried for consumers; the belief's tracker estimates the velocity itself from
/// the positions, so what it learns and what the reveal-time rule assumes agree.
struct AgentObservation {
  AgentObservation() = default;
  /// A constructor, not an aggregate, so {t, x, y, speed} (no heading) still reads whole.
  AgentObservation(double t_, double x_, double y_, double speed_,
                   std::optional<double> heading_ = std::nullopt)
      : t(t_), x(x_), y(y_), speed(speed_), heading(heading_) {}

  double t = 0.0;
  double x = 0.0;
  double y = 0.0;
  double speed = 0.0;
  std::optional<double> heading;
};

/// Tuning of the tracker, the anchors, the bands, the gate, the belief update and the reveal.
struct PredictionParams {
  /// Standard deviation of the observed position (m) the sensor states; 0 for a noise-free
  /// twin. The tracker's R and the first observation's likelihood use it.
  double observation_noise = 0.0;
  /// What a hypothesis's one-cycle-ahead prediction gets wrong beyond the tracker's innovation
  /// (m, per coordinate): the likelihood's covariance is S + model_error²·I. At the first
  /// observation (no anchor yet) σ = sqrt(observation_noise² + model_error²) against the script.
  double model_error = 0.02;
  /// No posterior drops below this (then renormalised): log-space updates cannot underflow,
  /// and a hypothesis that once looked wrong can still come back.
  double probability_floor = 1e-9;
  /// Hypotheses count as told apart once the evidence of the observations between them (the
  /// log-likelihood ratio) reaches separation_sigmas²/2 nats: what one observation this many σ
  /// off gives.
  double separation_sigmas = 3.0;
  /// Added to the separation time: one planning cycle to observe and react (s).
  double reaction_time = 0.1;
  /// Hypotheses below this posterior no longer count for the reveal time.
  double min_probability = 1e-3;
  TrackerParams tracker;  ///< planner/predict/agent_tracker
  RateParams rate;        ///< planner/predict/route_anchor
  BandParams band;        ///< planner/predict/route_band
  GateParams gate;        ///< planner/predict/fit_gate
};

/// Throws std::invalid_argument naming the field: non-finite values, negative noise or
/// model error, both zero (σ would be 0), probability_floor outside (0, 0.01],
/// separation_sigmas ≤ 0, reaction_time < 0, min_probability outside [0, 1), and what the
/// tracker's, rate's, band's and gate's Validate reject.
void Validate(const PredictionParams& params);

/// σ of the first observation's likelihood: sqrt(observation_noise² + model_error²).
double PositionSigma(const PredictionParams& params);

/// An agent's tracker, its hypotheses re-anchored on it, the posterior over them and the
/// catch-all future (README "Prediction that follows the observation").
///
/// Futures of an agent: its hypotheses 0..H−1 and the catch-all, index H (kCatchAll name),
/// which is in force while the gate says the agent fits none of them (planner/predict/
/// fit_gate). While it is, the agent has the catch-all as its one future, probability 1: no
/// hypothesis explains the track, so the product of joint futures holds the catch-all in place
/// of each (FutureProbability); the hypotheses' posteriors are frozen and come back as they
/// were when one fits again.
class AgentBelief final {
 public:
  /// Name of the catch-all future.
  static constexpr const char* kCatchAll = "catch_all";

  /// Throws std::invalid_argument if there is no hypothesis, two share a name (or one is
  /// named kCatchAll), a prior is negative or not finite, the priors do not sum to 1 within
  /// kProbabilitySumTolerance (planner/core/problem_validation.h), or `params` is invalid.
  /// Priors are normalised and floored like posteriors.
  AgentBelief(std::string agent, std::vector<Hypothesis> hypotheses, PredictionParams params = {});

  /// One observation: (1) Bayes, p_i ∝ p_i · N(z; ẑ_i, S + model_error²·I) in log space, ẑ_i
  /// hypothesis i's prediction from its last anchor to t (at the first observation: its
  /// script's position at t, σ = PositionSigma), S the tracker's innovation covariance; then
  /// floored and renormalised (skipped while the catch-all is in force); (2) the tracker's
  /// update; (3) every hypothesis re-anchored (RouteAnchor); (4) the gate. While hypotheses
  /// predict the same position the likelihoods are equal and nothing changes. Throws
  /// std::invalid_argument for a non-finite observation or one older than the last.
  void Update(const AgentObservation& observation);

  /// Predicted poses of future f (a hypothesis, or H: the catch-all) at now + k·dt, k = 0..N
  /// (t relative to now), from the last observation to `now` — the time the plan starts, at
  /// or after the observation — and on: the hypothesis at its estimated rate
  /// (HypothesisTrajectory), the catch-all straight (CatchAllTrajectory). Throws
  /// std::runtime_error before the first observation, std::out_of_range for a bad f,
  /// std::invalid_argument if now is before the last observation.
  std::vector<TimedPose> Predict(int future, double now, const Horizon& horizon) const;
  /// The uncertainty band of future f over the same times (route_band). Same errors.
  RouteBand Band(int future, double now, const Horizon& horizon) const;

  /// Time from now until observations tell this agent's hypotheses apart: for each pair of
  /// hypotheses (posterior ≥ min_probability), with the agent on a's prediction the evidence
  /// against b accrues, observation by observation (every dt), as |ẑ_b − z|²/2σ² — ẑ_b b's
  /// one-cycle-ahead prediction re-anchored as Update does it, σ² the likelihood's per
  /// coordinate — and the pair is revealed at the observation where both directions have
  /// reached separation_sigmas²/2 nats; the agent at its first revealed pair, plus
  /// reaction_time. 0 if fewer than two hypotheses carry min_probability or the catch-all is
  /// in force (nothing left to reveal); +infinity if no pair is revealed within the horizon.
  /// Same errors as Predict.
  double RevealTime(double now, const Horizon& horizon) const;

  /// Whether at least two hypotheses carry min_probability and no catch-all is in force.
  bool Uncertain() const;
  /// Index of the most probable hypothesis (the first among equals).
  int MostProbable() const;
  /// Whether the catch-all is in force.
  bool catch_all() const { return gate_.catch_all(); }
  /// The futures in force, in order: the hypotheses, or {H} under the catch-all.
  std::vector<int> Futures() const;
  /// Name and probability of future f (0 ≤ f ≤ H): a hypothesis's posterior (0 under the
  /// catch-all), the catch-all's 1 when in force and 0 otherwise.
  const std::string& FutureName(int future) const;
  double FutureProbability(int future) const;
  /// H + 1: hypotheses and the catch-all.
  int FutureCount() const { return static_cast<int>(hypotheses_.size()) + 1; }

  const std::string& agent() const { return agent_; }
  const std::vector<Hypothesis>& hypotheses() const { return hypotheses_; }
  /// Posterior per hypothesis, in hypothesis order; sums to 1.
  const std::vector<double>& probabilities() const { return probabilities_; }
  const PredictionParams& params() const { return params_; }
  const std::optional<AgentObservation>& last_observation() const { return last_; }
  const AgentTracker& tracker() const { return tracker_; }
  /// Hypothesis i's anchor after the last observation (none before it).
  const std::optional<RouteAnchor>& anchor(int i) const { return anchors_.at(i); }

 private:
  void FloorAndNormalise();
  void RequireFuture(int future) const;
  // the likelihood's variance per coordinate for a one-cycle-ahead prediction
  double StepVariance(double dt) const;
  // time from now at which observations on hypothesis a's prediction have given
  // separation_sigmas²/2 nats against b
  double EvidenceTime(const std::vector<TimedPose>& on_a, int b, double now, double dt,
                      double variance) const;

  std::string agent_;
  std::vector<Hypothesis> hypotheses_;
  std::vector<PhaseProfile> phases_;
  PredictionParams params_;
  std::vector<double> probabilities_;
  std::optional<AgentObservation> last_;
  AgentTracker tracker_;
  std::vector<std::optional<RouteAnchor>> anchors_;
  FitGate gate_;
  std::string catch_all_name_ = kCatchAll;
};

/// One joint future of all agents: which hypothesis each follows and its probability.
struct JointFuture {
  std::string name;             ///< "agent=hypothesis" per agent, comma-separated, agent order
  double probability = 1.0;     ///< product of the agents' posteriors
  std::vector<int> hypotheses;  ///< per agent (in input order), the hypothesis index
};

/// The cartesian product of the agents' futures in force (AgentBelief::Futures; the last agent
/// varies fastest); an agent with one hypothesis, or under its catch-all, is certain and
/// multiplies by 1. `hypotheses` holds future indices (H: the catch-all). No agents: one
/// future "no_agents". Probabilities sum to 1 because each agent's do.
std::vector<JointFuture> JointFutures(const std::vector<AgentBelief>& beliefs);

/// Reveal time of the joint futures: the earliest RevealTime among the agents that are
/// still Uncertain(), since the first agent to reveal already splits the futures and the
/// trunk can be locked no further than that (README "Two choices the paper leaves open").
/// 0 if no agent is uncertain.
double JointRevealTime(const std::vector<AgentBelief>& beliefs, double now, const Horizon& horizon);

}  // namespace ddp::planner
