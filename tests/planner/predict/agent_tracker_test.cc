#include "planner/predict/agent_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace ddp::planner {
namespace {

TEST(AgentTrackerTest, LearnsAConstantVelocityFromNoisyPositions) {
  AgentTracker tracker({}, 0.05);
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 0.05);
  const Eigen::Vector2d v(0.8, -0.3);
  for (int k = 0; k <= 50; ++k) {
    const double t = 0.1 * k;
    tracker.Update(t, Eigen::Vector2d(1.0, 2.0) + t * v + Eigen::Vector2d(n(rng), n(rng)));
  }
  const TrackState& s = tracker.state();
  EXPECT_DOUBLE_EQ(s.t, 5.0);
  const Eigen::Vector2d verr = s.velocity() - v;
  // within 3 σ of its own covariance, and that σ is useful (well under the speed)
  EXPECT_LT(verr.dot(s.velocity_cov().inverse() * verr), 11.8);  // χ²(2) 99.7 %
  EXPECT_LT(std::sqrt(s.velocity_cov().trace() / 2), 0.4);
  EXPECT_LT(std::sqrt(s.position_cov().trace() / 2), 0.05);  // better than one observation
}

TEST(AgentTrackerTest, PredictionGrowsTheCovarianceAndMovesAtTheVelocity) {
  AgentTracker tracker({}, 0.0);
  tracker.Update(0.0, {0.0, 0.0});
  tracker.Update(0.1, {0.1, 0.0});
  const TrackState now = tracker.state();
  const TrackState later = tracker.PredictTo(1.1);
  EXPECT_NEAR(later.position().x(), now.position().x() + now.velocity().x(), 1e-12);
  EXPECT_GT(later.position_cov()(0, 0), now.position_cov()(0, 0));
  EXPECT_GT(tracker.InnovationCov(1.1)(0, 0), later.position_cov()(0, 0));  // + R
  EXPECT_NEAR(tracker.observation_variance(), 0.01 * 0.01, 1e-15);          // the floor alone
}

TEST(AgentTrackerTest, RejectsBadInput) {
  EXPECT_THROW(AgentTracker({}, -0.1), std::invalid_argument);
  EXPECT_THROW(AgentTracker({}, NAN), std::invalid_argument);
  TrackerParams zero;
  zero.acceleration_noise = 0.0;
  try {
    AgentTracker t(zero, 0.1);
    ADD_FAILURE() << "no error for acceleration_noise 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tracker.acceleration_noise"), std::string::npos);
  }
  AgentTracker tracker({}, 0.1);
  EXPECT_THROW(tracker.PredictTo(0.0), std::runtime_error);
  tracker.Update(1.0, {0.0, 0.0});
  EXPECT_THROW(tracker.Update(0.5, {0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(tracker.Update(2.0, {NAN, 0.0}), std::invalid_argument);
  EXPECT_THROW(tracker.PredictTo(0.5), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::planner
