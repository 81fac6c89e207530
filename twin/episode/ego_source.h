#pragma once

/// @file
/// Where an episode's ego comes from (`--bridge`): in the twin, the physics' car, localised
/// from its true pose and measured on it; on a real car (`serial:`), the car itself, known to
/// the twin only through the stack's estimate, which the world mirrors among the virtual
/// agents. The loop asks the source; it has no real-car branches of its own.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "planner/geometry/path.h"
#include "planner/stack/autonomy_stack.h"
#include "planner/stack/ego_estimator.h"
#include "twin/scenario/localisation_settings.h"
#include "twin/world/world.h"

namespace ddp::twin {

/// The ego as one episode knows it, besides the link's odometry.
class EgoSource {
 public:
  /// What the twin knows of the ego at a tick.
  struct Reading {
    std::optional<planner::LocalisationFix> localisation;  ///< a fix for the stack, if due
    double s = 0.0;  ///< progress: arc length on the ego path (m), what the goal is on
  };

  EgoSource() = default;
  EgoSource(const EgoSource&) = delete;
  EgoSource& operator=(const EgoSource&) = delete;
  virtual ~EgoSource() = default;

  /// The reading at `now` (call every tick, times increasing), from the world's ego and the
  /// stack's watch after the previous tick.
  virtual Reading Sense(double now, const EgoTruth& truth, const planner::StackWatch& last) = 0;
  /// After the tick's command, before the physics steps: where the world has the ego.
  virtual void Mirror(World& world, const planner::StackWatch& watch, double steering) = 0;
  /// How the stack's ego estimate is made (the metrics' `estimate`).
  virtual std::string Describe() const = 0;
};

/// The twin's ego (`real_car` false): fixes from a LocalisationSensor on the physics' pose,
/// progress on that pose; the physics moves the car, so Mirror does nothing. A real car's:
/// no fixes (odometry from the surveyed start pose), progress on the stack's own estimate,
/// its estimated pose placed into the world (contacts against virtual agents).
std::unique_ptr<EgoSource> MakeEgoSource(bool real_car, const planner::Path& path,
                                         const LocalisationSettings& localisation,
                                         std::uint64_t seed);

}  // namespace ddp::twin
