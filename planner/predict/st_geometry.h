#pragma once

/// @file
/// ST obstacles from geometry (README "Two choices the paper leaves open"):
/// for each sample of an agent's trajectory, the ego arc lengths s at which the ego footprint,
/// placed on its path at s, would overlap the agent's footprint inflated by a margin.
///
/// Exactness. On each straight segment of the ego path (and on the straight extensions beyond
/// its ends) the ego rectangle only translates, so the separating-axis test of two rectangles
/// becomes four linear inequalities in s; their solution is the exact interval of overlap.
/// There is no disc cover and so no lateral over-approximation: a band computed with margin 0
/// is the exact set of overlapping (or touching) placements, widened by 1e-9 m for rounding.
/// The over-approximations left are: (1) the margin inflates the agent rectangle on every side
/// (a (length + 2·margin) × (width + 2·margin) rectangle), which exceeds the set of points
/// within `margin` of it only near its corners, by at most (√2 − 1)·margin; (2) the blocked
/// set at one instant is reported as its hull [min, max] (it is one interval unless the path
/// comes back near the agent); (3) the agent's motion between two samples is covered by one
/// rectangle (SweptInterval), and each band sample holds the steps on both sides of it, so the
/// band, linear between samples, holds the agent at every instant: it over-covers by up to one
/// step of the agent's motion (a sampled band left the motion between samples out: an agent
/// entering the path between two samples was absent until the next one).

#include <optional>
#include <string>
#include <vector>

#include "planner/core/st_obstacle.h"
#include "planner/geometry/agent_motion.h"
#include "planner/geometry/footprint.h"
#include "planner/geometry/path.h"
#include "planner/geometry/pose2.h"
#include "planner/geometry/timed_pose.h"
#include "planner/predict/route_band.h"

namespace ddp::planner {

/// The arc lengths s at which the ego footprint on ego_path at s (reference point at
/// PointAt(s), oriented along HeadingAt(s)) overlaps or touches `agent` inflated by `margin`
/// on every side, as their hull; nothing when no s does. Throws std::invalid_argument as
/// ObstaclesFromTrajectory does for the footprints, the margin and the pose.
std::optional<SInterval> BlockedInterval(const Path& ego_path, const Footprint& ego,
                                         const Pose2& agent, const Footprint& agent_footprint,
                                         double margin);

/// The arc lengths at which the ego footprint overlaps or touches the agent, inflated by
/// `margin`, at some instant while it moves from pose `a` to pose `b` (consecutive samples):
/// the placements blocked by one rectangle that holds the agent throughout, assuming that
/// between the samples its centre follows a route that turns one way, by the heading change
/// from a to b (less than 150°), and its heading stays between theirs; exact for a straight
/// leg. Throws as BlockedInterval does.
std::optional<SInterval> SweptInterval(const Path& ego_path, const Footprint& ego, const Pose2& a,
                                       const Pose2& b, const Footprint& agent_footprint,
                                       double margin);

/// The agent's obstacles on the ego path, holding its continuous motion: sample j carries the
/// hull of SweptInterval over the steps before and after it (a single sample: BlockedInterval
/// at its pose); consecutive blocked samples form one StObstacle, and an unblocked sample in
/// between (the agent leaves the path and comes back) starts another.
/// Throws std::invalid_argument naming the field when a footprint dimension is not positive
/// and finite, an offset or pose is not finite, margin is negative or not finite, or the
/// sample times are not finite and strictly increasing.
std::vector<StObstacle> ObstaclesFromTrajectory(const Path& ego_path, const Footprint& ego,
                                                const std::vector<TimedPose>& agent,
                                                const Footprint& agent_footprint, double margin,
                                                const std::string& agent_name);

/// The agent's obstacles for an uncertainty band (planner/predict/route_band): at each step
/// the footprint (widened by the samples' `lateral`) swept over every arc of the route the band
/// reaches between its two samples, one SweptInterval per straight leg of the route (a leg
/// that ends at a vertex turns to the next leg's heading there), hulled; then samples and
/// obstacles as ObstaclesFromTrajectory makes them. Throws std::invalid_argument as
/// ObstaclesFromTrajectory does, and naming band[j] for times that are not finite and
/// increasing, s_lo > s_hi, a non-finite bound or a negative lateral.
std::vector<StObstacle> ObstaclesFromBand(const Path& ego_path, const Footprint& ego,
                                          const RouteBand& band, const Footprint& agent_footprint,
                                          double margin, const std::string& agent_name);

/// Samples a scripted motion at steps k = 0..steps: t = k·dt on the planning clock, pose
/// m.PoseAt(t_now + k·dt). Throws std::invalid_argument if dt ≤ 0, steps < 0 or t_now is not
/// finite.
std::vector<TimedPose> SampleTrajectory(const AgentMotion& m, double t_now, double dt, int steps);

}  // namespace ddp::planner
