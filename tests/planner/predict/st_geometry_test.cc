#include "planner/predict/st_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>
#include <vector>

#include "planner/geometry/speed_profile.h"

namespace ddp::planner {
namespace {

const Footprint kEgo{0.5, 0.3, 0.15};  // 1/10-scale car, reference point on the rear axle
const Footprint kPed{0.5, 0.5, 0.0};   // a pedestrian's square
const Footprint kCar{0.55, 0.3, 0.0};  // another 1/10-scale car, pose at its centre
constexpr double kMargin = 0.2;

// --- an independent rectangle overlap test (edges and containment, no separating axes) ---

using Quad = std::array<Eigen::Vector2d, 4>;

Quad Rect(const Eigen::Vector2d& center, double heading, double half_l, double half_w) {
  const Eigen::Vector2d v(std::cos(heading), std::sin(heading)), w(-v.y(), v.x());
  return {center + half_l * v - half_w * w, center + half_l * v + half_w * w,
          center - half_l * v + half_w * w, center - half_l * v - half_w * w};  // CCW
}

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

bool Inside(const Quad& q, const Eigen::Vector2d& p) {
  for (int i = 0; i < 4; ++i) {
    if (Cross(q[(i + 1) % 4] - q[i], p - q[i]) < 0) return false;
  }
  return true;
}

bool SegmentsMeet(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                  const Eigen::Vector2d& d) {
  const double d1 = Cross(b - a, c - a), d2 = Cross(b - a, d - a);
  const double d3 = Cross(d - c, a - c), d4 = Cross(d - c, b - c);
  return ((d1 <= 0 && d2 >= 0) || (d1 >= 0 && d2 <= 0)) &&
         ((d3 <= 0 && d4 >= 0) || (d3 >= 0 && d4 <= 0));
}

bool Overlap(const Quad& a, const Quad& b) {
  for (int i = 0; i < 4; ++i) {
    if (Inside(a, b[i]) || Inside(b, a[i])) return true;
    for (int j = 0; j < 4; ++j) {
      if (SegmentsMeet(a[i], a[(i + 1) % 4], b[j], b[(j + 1) % 4])) return true;
    }
  }
  return false;
}

// the ego rectangle placed on the path at s, as the semantics define it
Quad EgoAt(const Path& path, double s, const Footprint& ego) {
  return Rect(path.PointAt(s) + ego.center_offset * path.TangentAt(s), path.HeadingAt(s),
              ego.length / 2, ego.width / 2);
}

Quad AgentInflated(const Pose2& p, const Footprint& f, double margin) {
  const Eigen::Vector2d v(std::cos(p.heading), std::sin(p.heading));
  return Rect(Eigen::Vector2d(p.x, p.y) + f.center_offset * v, p.heading, f.length / 2 + margin,
              f.width / 2 + margin);
}

// --- hand-computed cases ---

TEST(StGeometryTest, PedestrianCrossingGivesHandComputedBand) {
  // ego along +x; the pedestrian walks +y at 1 m/s along x = 10 from y = −3.05. It blocks the
  // path while |y| ≤ 0.15 + 0.25 + 0.2 = 0.6, i.e. t ∈ [2.45, 3.65]; the steps that hold part of
  // that are [2.4, 2.5] … [3.6, 3.7], so the band spans the samples t = 2.4 … 3.7 (a sampled
  // band began at 2.5 and missed the entry at 2.45); there |s + 0.15 − 10| ≤ 0.25 + 0.25 + 0.2
  // → s ∈ [9.15, 10.55] (the walk is across the path: it widens nothing along it).
  const Path ego_path({{0, 0}, {20, 0}});
  const AgentMotion ped(Path({{10, -3.05}, {10, 5}}), SpeedProfile::Constant(1.0));
  const auto traj = SampleTrajectory(ped, 0.0, 0.1, 60);
  const auto obs = ObstaclesFromTrajectory(ego_path, kEgo, traj, kPed, kMargin, "ped");
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_EQ(obs[0].agent, "ped");
  ASSERT_EQ(obs[0].samples.size(), 14u);
  EXPECT_NEAR(obs[0].t_begin(), 2.4, 1e-9);
  EXPECT_NEAR(obs[0].t_end(), 3.7, 1e-9);
  for (const BandSample& b : obs[0].samples) {
    EXPECT_NEAR(b.s_lo, 9.15, 1e-6);
    EXPECT_NEAR(b.s_hi, 10.55, 1e-6);
  }
}

TEST(StGeometryTest, CarInTheOtherLaneDoesNotBlock) {
  // lane centres 0.8 m apart > 0.15 + 0.15 + 0.2: no contact, no obstacle
  const Path ego_path({{0, 0}, {20, 0}});
  const AgentMotion oncoming(Path({{20, 0.8}, {0, 0.8}}), SpeedProfile::Constant(2.0));
  const auto traj = SampleTrajectory(oncoming, 0.0, 0.1, 50);
  EXPECT_TRUE(ObstaclesFromTrajectory(ego_path, kEgo, traj, kCar, kMargin, "car").empty());
  // the same car 0.45 m off the centre line (< 0.5) blocks the whole time
  const AgentMotion close(Path({{20, 0.45}, {0, 0.45}}), SpeedProfile::Constant(2.0));
  const auto blocked = ObstaclesFromTrajectory(
      ego_path, kEgo, SampleTrajectory(close, 0.0, 0.1, 50), kCar, kMargin, "car");
  ASSERT_EQ(blocked.size(), 1u);
  EXPECT_EQ(blocked[0].samples.size(), 51u);
}

TEST(StGeometryTest, LeadCarGivesBandMovingWithIt) {
  // lead car centre x_a = 5 + t: |s + 0.15 − x_a| ≤ 0.25 + 0.275 + 0.2; each sample holds the
  // steps on both sides of it, where x_a runs over [5 + t − 0.1, 5 + t + 0.1] (clipped to the
  // trajectory's ends)
  const Path ego_path({{0, 0}, {30, 0}});
  const AgentMotion lead(Path({{5, 0}, {40, 0}}), SpeedProfile::Constant(1.0));
  const auto obs = ObstaclesFromTrajectory(ego_path, kEgo, SampleTrajectory(lead, 0.0, 0.1, 50),
                                           kCar, kMargin, "lead");
  ASSERT_EQ(obs.size(), 1u);
  ASSERT_EQ(obs[0].samples.size(), 51u);
  for (const BandSample& b : obs[0].samples) {
    EXPECT_NEAR(b.s_lo, 5 + std::max(b.t - 0.1, 0.0) - 0.15 - 0.725, 1e-6);
    EXPECT_NEAR(b.s_hi, 5 + std::min(b.t + 0.1, 5.0) - 0.15 + 0.725, 1e-6);
  }
}

TEST(StGeometryTest, PathExtendsStraightBeyondItsEnd) {
  const Path ego_path({{0, 0}, {5, 0}});
  const auto blocked = BlockedInterval(ego_path, kEgo, {8, 0, 0}, kCar, kMargin);
  ASSERT_TRUE(blocked.has_value());
  EXPECT_NEAR(blocked->lo, 8 - 0.15 - 0.725, 1e-6);
  EXPECT_NEAR(blocked->hi, 8 - 0.15 + 0.725, 1e-6);
}

TEST(StGeometryTest, LShapedPath) {
  const Path ego_path({{0, 0}, {10, 0}, {10, 10}});
  // stationary car on the second leg at (10, 5), heading +y: ego centre y = s − 9.85,
  // |s − 9.85 − 5| ≤ 0.25 + 0.275 + 0.2
  const auto second = BlockedInterval(ego_path, kEgo, {10, 5, M_PI / 2}, kCar, kMargin);
  ASSERT_TRUE(second.has_value());
  EXPECT_NEAR(second->lo, 14.85 - 0.725, 1e-6);
  EXPECT_NEAR(second->hi, 14.85 + 0.725, 1e-6);
  // a box at the corner, (10.5, 0) heading +x, inflated to x ∈ [10.05, 10.95], y ∈ ±0.35:
  // first leg (ego x ∈ [s − 0.1, s + 0.4]) from s = 9.65 to the corner s = 10; second leg
  // (ego x ∈ [9.85, 10.15], y ∈ [s − 10.1, s − 9.6]) from s = 10 to 10.45
  const Footprint box{0.5, 0.3, 0.0};
  const auto corner = BlockedInterval(ego_path, kEgo, {10.5, 0, 0}, box, kMargin);
  ASSERT_TRUE(corner.has_value());
  EXPECT_NEAR(corner->lo, 9.65, 1e-6);
  EXPECT_NEAR(corner->hi, 10.45, 1e-6);
  // beside the first leg, 1 m to the right of it: nothing
  EXPECT_FALSE(BlockedInterval(ego_path, kEgo, {5, -1, 0}, box, kMargin).has_value());
}

TEST(StGeometryTest, AgentThatLeavesAndComesBackGivesTwoObstacles) {
  const Path ego_path({{0, 0}, {20, 0}});
  std::vector<TimedPose> traj;
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.1 * k;
    const double y = 1.55 * std::cos(M_PI * t / 2);  // on the path at t ≈ 1 and t ≈ 3
    traj.push_back({t, {10, y, M_PI / 2}});
  }
  const auto obs = ObstaclesFromTrajectory(ego_path, kEgo, traj, kPed, kMargin, "ped");
  ASSERT_EQ(obs.size(), 2u);
  EXPECT_LT(obs[0].t_end(), 1.5);
  EXPECT_GT(obs[1].t_begin(), 2.5);
  // every band sample is on the path itself or next to a sample that is (the step between
  // them holds part of the contact)
  auto on_path = [](double t) { return std::abs(1.55 * std::cos(M_PI * t / 2)) <= 0.6 + 1e-9; };
  for (const StObstacle& o : obs) {
    for (const BandSample& b : o.samples) {
      EXPECT_TRUE(on_path(b.t) || on_path(b.t - 0.1) || on_path(b.t + 0.1)) << b.t;
    }
  }
}

TEST(StGeometryTest, SampleTrajectoryUsesPlanningClock) {
  const AgentMotion m(Path({{0, 0}, {10, 0}}), SpeedProfile::Constant(2.0));
  const auto traj = SampleTrajectory(m, 1.0, 0.5, 4);
  ASSERT_EQ(traj.size(), 5u);
  EXPECT_DOUBLE_EQ(traj[0].t, 0.0);
  EXPECT_DOUBLE_EQ(traj[4].t, 2.0);
  EXPECT_NEAR(traj[0].pose.x, 2.0, 1e-12);
  EXPECT_NEAR(traj[4].pose.x, 6.0, 1e-12);
  EXPECT_THROW(SampleTrajectory(m, 0.0, 0.0, 4), std::invalid_argument);
  EXPECT_THROW(SampleTrajectory(m, 0.0, 0.1, -1), std::invalid_argument);
}

TEST(StGeometryTest, RejectsBadInput) {
  const Path p({{0, 0}, {5, 0}});
  const std::vector<TimedPose> ok = {{0.0, {1, 0, 0}}, {0.1, {1, 0, 0}}};
  EXPECT_THROW(ObstaclesFromTrajectory(p, {0, 0.3, 0}, ok, kCar, 0.1, "a"), std::invalid_argument);
  EXPECT_THROW(ObstaclesFromTrajectory(p, kEgo, ok, {0.5, -1, 0}, 0.1, "a"), std::invalid_argument);
  EXPECT_THROW(ObstaclesFromTrajectory(p, kEgo, ok, kCar, -0.1, "a"), std::invalid_argument);
  EXPECT_THROW(ObstaclesFromTrajectory(p, kEgo, ok, kCar, NAN, "a"), std::invalid_argument);
  const std::vector<TimedPose> unsorted = {{0.1, {1, 0, 0}}, {0.1, {1, 0, 0}}};
  EXPECT_THROW(ObstaclesFromTrajectory(p, kEgo, unsorted, kCar, 0.1, "a"), std::invalid_argument);
  const std::vector<TimedPose> nan_pose = {{0.0, {1, NAN, 0}}};
  EXPECT_THROW(ObstaclesFromTrajectory(p, kEgo, nan_pose, kCar, 0.1, "a"), std::invalid_argument);
  EXPECT_THROW(BlockedInterval(p, kEgo, {1, 0, INFINITY}, kCar, 0.1), std::invalid_argument);
  EXPECT_TRUE(ObstaclesFromTrajectory(p, kEgo, {}, kCar, 0.1, "a").empty());
}

// --- brute force: the band never misses a contact, and its ends are contacts ---

Path RandomPath(std::mt19937& rng) {
  std::uniform_int_distribution<int> count(2, 6);
  std::uniform_real_distribution<double> len(0.4, 4.0), turn(-1.6, 1.6);
  std::vector<Point2> pts = {{0, 0}};
  double heading = 0.0;
  const int n = count(rng);
  for (int i = 1; i < n; ++i) {
    pts.push_back(pts.back() + len(rng) * Eigen::Vector2d(std::cos(heading), std::sin(heading)));
    heading += turn(rng);
  }
  return Path(pts);
}

TEST(StGeometryTest, BruteForceNeverMissesAContactAndIsTight) {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int contacts = 0, empty = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Path path = RandomPath(rng);
    const Footprint ego{0.3 + 0.4 * u(rng), 0.15 + 0.2 * u(rng), 0.3 * u(rng)};
    const Footprint agent{0.2 + 0.8 * u(rng), 0.2 + 0.4 * u(rng), 0.3 * (u(rng) - 0.5)};
    const double margin = trial % 4 == 0 ? 0.0 : 0.3 * u(rng);
    const double s_near = -2.0 + (path.length() + 4.0) * u(rng);
    const Point2 near = path.PointAt(s_near) + 3.0 * (u(rng) - 0.5) *
                                                   Eigen::Vector2d(-path.TangentAt(s_near).y(),
                                                                   path.TangentAt(s_near).x());
    const Pose2 pose{near.x(), near.y(), 2 * M_PI * u(rng)};
    const auto band = BlockedInterval(path, ego, pose, agent, margin);
    const Quad a = AgentInflated(pose, agent, margin);
    bool any = false;
    const Point2 at(pose.x, pose.y);
    for (double s = -4.0; s <= path.length() + 4.0; s += 0.005) {
      // far placements cannot touch (every corner lies within 1.9 m of its reference point)
      if ((path.PointAt(s) - at).norm() > 3.0) continue;
      if (!Overlap(EgoAt(path, s, ego), a)) continue;
      any = true;
      ++contacts;
      ASSERT_TRUE(band.has_value()) << "trial " << trial << ": contact at s = " << s;
      ASSERT_GE(s, band->lo) << "trial " << trial;
      ASSERT_LE(s, band->hi) << "trial " << trial;
    }
    if (!band) {
      ++empty;
      continue;
    }
    // tightness: just inside each end of the hull the rectangles are in contact (exact SAT)
    const Quad a_tol = AgentInflated(pose, agent, margin + 1e-6);
    const double eps = std::min(1e-7, (band->hi - band->lo) / 2);
    EXPECT_TRUE(Overlap(EgoAt(path, band->lo + eps, ego), a_tol)) << "trial " << trial;
    EXPECT_TRUE(Overlap(EgoAt(path, band->hi - eps, ego), a_tol)) << "trial " << trial;
    if (!any) {
      EXPECT_LT(band->hi - band->lo, 0.01) << "band without sampled contact";
    }
  }
  EXPECT_GT(contacts, 10000);  // the cases do exercise contacts
  EXPECT_GT(empty, 10);        // and misses
}

TEST(StGeometryTest, TrajectoryBandsAreTheHullsOfTheSweptSteps) {
  // the pruning of path pieces must not change any sample: each is the hull of the steps on
  // both sides of it
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int blocked_samples = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Path path = RandomPath(rng);
    std::vector<TimedPose> traj;
    Eigen::Vector2d p = path.PointAt(path.length() * u(rng)) + Eigen::Vector2d(u(rng), u(rng));
    double heading = 2 * M_PI * u(rng);
    for (int k = 0; k <= 50; ++k) {
      traj.push_back({0.1 * k, {p.x(), p.y(), heading}});
      heading += 0.4 * (u(rng) - 0.5);
      p += 0.15 * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    }
    const auto obs = ObstaclesFromTrajectory(path, kEgo, traj, kCar, 0.1, "x");
    std::vector<std::optional<SInterval>> got(traj.size());
    for (const StObstacle& o : obs) {
      for (const BandSample& b : o.samples) {
        const size_t k = static_cast<size_t>(std::lround(b.t / 0.1));
        ASSERT_FALSE(got[k].has_value()) << "sample in two obstacles";
        got[k] = SInterval{b.s_lo, b.s_hi};
      }
    }
    for (size_t k = 0; k < traj.size(); ++k) {
      std::optional<SInterval> want;
      for (size_t j : {k - 1, k}) {
        if (k == 0 && j == k - 1) continue;
        if (j + 1 >= traj.size()) continue;
        const auto sw = SweptInterval(path, kEgo, traj[j].pose, traj[j + 1].pose, kCar, 0.1);
        if (!sw) continue;
        want = want ? SInterval{std::min(want->lo, sw->lo), std::max(want->hi, sw->hi)} : *sw;
      }
      ASSERT_EQ(got[k].has_value(), want.has_value()) << "trial " << trial << " k " << k;
      if (!want) continue;
      ++blocked_samples;
      EXPECT_EQ(got[k]->lo, want->lo);
      EXPECT_EQ(got[k]->hi, want->hi);
    }
    // obstacles are maximal runs: consecutive obstacles have an unblocked sample between
    for (size_t i = 1; i < obs.size(); ++i) {
      const size_t end = static_cast<size_t>(std::lround(obs[i - 1].t_end() / 0.1));
      EXPECT_FALSE(got[end + 1].has_value());
    }
  }
  EXPECT_GT(blocked_samples, 500);
}

// Issue #9: the band holds the agent's continuous motion, not only its samples. Agents follow
// random routes (corners up to 92°, legs longer than a step's travel) at up to 2 m/s, sampled
// at 0.1 s as the stack samples them; at every millisecond the exact blocked interval of the
// agent's true pose lies inside the band there.
TEST(StGeometryTest, BandsHoldTheMotionBetweenTheSamples) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int contacts = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const Path path = RandomPath(rng);
    const Path route = RandomPath(rng);
    // start near the ego path, rotated randomly
    const double rot = 2 * M_PI * u(rng);
    const Eigen::Vector2d origin =
        path.PointAt(path.length() * u(rng)) + Eigen::Vector2d(2 * u(rng) - 1, 2 * u(rng) - 1);
    std::vector<Point2> pts;
    for (const Point2& q : route.points()) {
      pts.push_back(origin + Eigen::Rotation2Dd(rot) * (q - route.points().front()));
    }
    const AgentMotion agent(Path(pts), SpeedProfile::Constant(0.3 + 1.7 * u(rng)));
    const Footprint fp = trial % 2 ? kCar : kPed;
    const double margin = 0.1 * u(rng);
    const auto obs =
        ObstaclesFromTrajectory(path, kEgo, SampleTrajectory(agent, 0.0, 0.1, 40), fp, margin, "a");
    for (int m = 0; m <= 4000; ++m) {
      const double t = m * 1e-3;
      const auto exact = BlockedInterval(path, kEgo, agent.PoseAt(t), fp, margin);
      if (!exact) continue;
      ++contacts;
      std::optional<SInterval> band;
      for (const StObstacle& o : obs) {
        if (const auto iv = o.BlockedAt(t)) band = iv;
      }
      ASSERT_TRUE(band.has_value()) << "trial " << trial << " t=" << t;
      ASSERT_LE(band->lo, exact->lo + 1e-9) << "trial " << trial << " t=" << t;
      ASSERT_GE(band->hi, exact->hi - 1e-9) << "trial " << trial << " t=" << t;
    }
  }
  EXPECT_GT(contacts, 20000);
}

}  // namespace
}  // namespace ddp::planner

namespace ddp::planner {
namespace {

// A band's obstacles hold the footprint at every arc of the band: brute force over arcs
// in [s_lo, s_hi] (and between the two samples of a step) on an L-shaped route, with lateral
// widening, against BlockedInterval of the widened footprint at that arc.
TEST(StGeometryBandTest, BandObstaclesHoldEveryArcOfTheBand) {
  const Path ego_path({{-5.0, 0.0}, {10.0, 0.0}});
  const Path route({{2.0, -4.0}, {2.0, -1.0}, {4.0, 1.0}, {4.0, 5.0}});
  RouteBand band{route, {}};
  for (int k = 0; k <= 30; ++k) {
    const double t = 0.1 * k;
    band.samples.push_back({t, 0.9 * t * 2.0, 1.3 * t * 2.0 + 0.1, 0.05 * t});
  }
  const std::vector<StObstacle> obs = ObstaclesFromBand(ego_path, kEgo, band, kPed, 0.1, "ped");
  ASSERT_FALSE(obs.empty());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 3000; ++trial) {
    const int k = static_cast<int>(u(rng) * 30);
    const double f = u(rng);
    const RouteBandSample& a = band.samples[k];
    const RouteBandSample& b = band.samples[k + 1];
    const double t = a.t + f * (b.t - a.t);
    // somewhere in the band at t: between the bounds interpolated, widened at most as b
    const double lo = a.s_lo + f * (b.s_lo - a.s_lo), hi = a.s_hi + f * (b.s_hi - a.s_hi);
    const double s = std::clamp(lo + u(rng) * (hi - lo), 0.0, route.length());
    const Point2 p = route.PointAt(s);
    const double widen = a.lateral + f * (b.lateral - a.lateral);
    const Footprint wide{kPed.length, kPed.width + 2.0 * widen, 0.0};
    const std::optional<SInterval> blocked =
        BlockedInterval(ego_path, kEgo, {p.x(), p.y(), route.HeadingAt(s)}, wide, 0.1);
    if (!blocked) continue;
    // the obstacle's band at t, linear between its samples, holds the blocked interval
    bool held = false;
    for (const StObstacle& o : obs) {
      for (size_t j = 0; j + 1 < o.samples.size(); ++j) {
        const BandSample& p0 = o.samples[j];
        const BandSample& p1 = o.samples[j + 1];
        if (t < p0.t - 1e-12 || t > p1.t + 1e-12) continue;
        const double g = (t - p0.t) / (p1.t - p0.t);
        held = held || (p0.s_lo + g * (p1.s_lo - p0.s_lo) <= blocked->lo + 1e-9 &&
                        p0.s_hi + g * (p1.s_hi - p0.s_hi) >= blocked->hi - 1e-9);
      }
    }
    EXPECT_TRUE(held) << "t " << t << " s " << s << ": blocked " << blocked->lo << " "
                      << blocked->hi;
  }
}

TEST(StGeometryBandTest, APointBandIsTheBlockedIntervalAndBadBandsAreRejected) {
  const Path ego_path({{-5.0, 0.0}, {10.0, 0.0}});
  const Path route({{3.0, -2.0}, {3.0, 2.0}});
  const RouteBand point{route, {{0.0, 2.0, 2.0, 0.0}}};
  const std::vector<StObstacle> obs = ObstaclesFromBand(ego_path, kEgo, point, kPed, 0.1, "ped");
  const std::optional<SInterval> exact =
      BlockedInterval(ego_path, kEgo, {3.0, 0.0, M_PI / 2}, kPed, 0.1);
  ASSERT_EQ(obs.size(), 1u);
  ASSERT_TRUE(exact);
  EXPECT_NEAR(obs[0].samples[0].s_lo, exact->lo, 1e-9);
  EXPECT_NEAR(obs[0].samples[0].s_hi, exact->hi, 1e-9);
  const RouteBand inverted{route, {{0.0, 2.0, 1.0, 0.0}}};
  EXPECT_THROW(ObstaclesFromBand(ego_path, kEgo, inverted, kPed, 0.1, "ped"),
               std::invalid_argument);
  const RouteBand negative{route, {{0.0, 1.0, 2.0, -0.1}}};
  EXPECT_THROW(ObstaclesFromBand(ego_path, kEgo, negative, kPed, 0.1, "ped"),
               std::invalid_argument);
  const RouteBand unordered{route, {{0.1, 1.0, 2.0, 0.0}, {0.1, 1.0, 2.0, 0.0}}};
  EXPECT_THROW(ObstaclesFromBand(ego_path, kEgo, unordered, kPed, 0.1, "ped"),
               std::invalid_argument);
}

}  // namespace
}  // namespace ddp::planner
