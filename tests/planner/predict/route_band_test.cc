#include "planner/predict/route_band.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "planner/predict/prediction.h"

namespace ddp::planner {
namespace {

// The shipped pedestrian (models/scenarios/pedestrian_may_cross.yaml): along the kerb, then it
// either walks on or turns to cross, pausing 2.95 s at the lane's edge.
AgentMotion WalksOn() {
  return AgentMotion(Path({{7.0, -0.85}, {4.8, -0.85}, {-12.0, -0.85}}),
                     SpeedProfile::Constant(0.45));
}
AgentMotion Crosses() {
  return AgentMotion(Path({{7.0, -0.85}, {4.8, -0.85}, {4.8, 2.0}}),
                     SpeedProfile::Piecewise({{6.75, 0.45}, {6.85, 0.0}, {9.8, 0.0}, {9.9, 0.45}}));
}

// The report's deviating truths (twin/scenario/truth_deviation.h): s'(t) = s(k·(t − τ)).
double TruthArc(const AgentMotion& m, double t, double shift, double scale) {
  return m.ArcAt(scale * (t - shift));
}

struct Deviation {
  double shift;
  double scale;
};

// Worst excursion (m) of the truth outside the band over the horizon, over every cycle from
// `from` on, observing the deviated truth at 10 Hz with seeded noise.
double WorstExcursion(const Deviation& d, double from, double noise, unsigned seed) {
  PredictionParams params;
  params.observation_noise = noise;
  AgentBelief belief("ped", {{"walks_on", 0.8, WalksOn()}, {"crosses", 0.2, Crosses()}}, params);
  const AgentMotion truth = Crosses();
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  const Horizon horizon{0.1, 50};
  double worst = 0.0;
  for (int c = 0; c <= 160; ++c) {
    const double t = 0.1 * c;
    const Pose2 p = truth.PoseAtArc(TruthArc(truth, t, d.shift, d.scale));
    belief.Update({t, p.x + n(rng), p.y + n(rng), 0.0});
    if (t < from) continue;
    const RouteBand band = belief.Band(1, t, horizon);
    for (const RouteBandSample& b : band.samples) {
      const double s = TruthArc(truth, t + b.t, d.shift, d.scale);
      worst = std::max({worst, b.s_lo - s, s - b.s_hi});
    }
  }
  return worst;
}

// What the band may miss by (m): a tracker's position is a few σ off now and then; the agent's
// margin (0.1 m and more) covers it in the ST obstacles.
constexpr double kTolerance = 0.05;

// An agent late, early, slow or fast on its route is inside its band after a few
// observations, through the pause and the turn, over the whole 5 s horizon.
TEST(RouteBandTest, DeviatingTruthsStayInsideTheBand) {
  const Deviation deviations[] = {{0.0, 1.0}, {0.5, 1.0}, {-0.5, 1.0}, {0.0, 0.7},
                                  {0.0, 1.3}, {1.0, 1.0}, {0.0, 0.5},  {0.3, 1.2}};
  for (const Deviation& d : deviations) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      EXPECT_LE(WorstExcursion(d, 1.0, 0.02, seed), kTolerance)
          << "shift " << d.shift << " scale " << d.scale << " seed " << seed;
    }
  }
}

TEST(RouteBandTest, NoisierObservationsStillHoldTheTruth) {
  for (const Deviation& d : {Deviation{0.5, 1.0}, Deviation{0.0, 0.7}, Deviation{0.0, 1.3}}) {
    EXPECT_LE(WorstExcursion(d, 1.0, 0.06, 4), 2 * kTolerance) << d.shift << " " << d.scale;
  }
}

// A scripted pause happens where the script put it, not when: observed 1 s late, the agent is
// predicted to walk on to the pause's place and stand there its scripted 2.95 s.
TEST(RouteBandTest, APauseHappensWhereNotWhen) {
  PredictionParams params;
  AgentBelief belief("ped", {{"crosses", 1.0, Crosses()}}, params);
  const AgentMotion truth = Crosses();
  for (int c = 0; c <= 60; ++c) {
    const double t = 0.1 * c;
    const Pose2 p = truth.PoseAtArc(TruthArc(truth, t, 1.0, 1.0));
    belief.Update({t, p.x, p.y, 0.0});
  }
  const Horizon horizon{0.1, 50};
  const std::vector<TimedPose> predicted = belief.Predict(0, 6.0, horizon);
  for (const TimedPose& tp : predicted) {
    const Pose2 p = truth.PoseAtArc(TruthArc(truth, 6.0 + tp.t, 1.0, 1.0));
    // within the tracker's lag behind a stop (the run-time script would be 0.45 m off)
    EXPECT_NEAR(tp.pose.x, p.x, 0.08) << "t + " << tp.t;
    EXPECT_NEAR(tp.pose.y, p.y, 0.08) << "t + " << tp.t;
  }
  // on the script's clock it would have been paused since t = 6.85 − 1 s ago ... and walked
  // on at 9.9: at 6 s + 4.5 s it is still standing, 1 s later than the script says
  const double pause_arc = truth.ArcAt(7.0);
  EXPECT_NEAR(std::hypot(predicted[45].pose.x - truth.PoseAtArc(pause_arc).x,
                         predicted[45].pose.y - truth.PoseAtArc(pause_arc).y),
              0.0, 0.08);
}

TEST(RouteBandTest, TheBandGrowsWithTheHorizonAndHoldsTheMiddle) {
  PredictionParams params;
  params.observation_noise = 0.02;
  AgentBelief belief("ped", {{"walks_on", 1.0, WalksOn()}}, params);
  for (int c = 0; c <= 20; ++c) {
    const Pose2 p = WalksOn().PoseAt(0.1 * c);
    belief.Update({0.1 * c, p.x, p.y, 0.0});
  }
  const RouteBand band = belief.Band(0, 2.0, {0.1, 50});
  const std::vector<TimedPose> middle = belief.Predict(0, 2.0, {0.1, 50});
  for (size_t k = 1; k < band.samples.size(); ++k) {
    const RouteBandSample& a = band.samples[k - 1];
    const RouteBandSample& b = band.samples[k];
    EXPECT_GE(b.s_hi - b.s_lo, a.s_hi - a.s_lo - 1e-12) << k;
    const double s = band.route.Project({middle[k].pose.x, middle[k].pose.y}).s;
    EXPECT_GE(s, b.s_lo) << k;
    EXPECT_LE(s, b.s_hi) << k;
  }
  EXPECT_LT(band.samples[0].s_hi - band.samples[0].s_lo, 0.1);    // a few σ of the track
  EXPECT_GT(band.samples[50].s_hi - band.samples[50].s_lo, 0.3);  // rate uncertainty × 5 s
}

TEST(RouteBandTest, RejectsBadInput) {
  const PhaseProfile profile(WalksOn());
  RouteAnchor anchor;
  anchor.t = 1.0;
  EXPECT_THROW(HypothesisBand(profile, anchor, 0.5, {0.1, 10}, {}), std::invalid_argument);
  EXPECT_THROW(HypothesisBand(profile, anchor, 1.0, {0.0, 10}, {}), std::invalid_argument);
  EXPECT_THROW(HypothesisBand(profile, anchor, 1.0, {0.1, -1}, {}), std::invalid_argument);
  BandParams bad;
  bad.rate_error = -0.1;
  EXPECT_THROW(Validate(bad), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::planner
