#include "twin/episode/ego_source.h"

#include "twin/sense/localisation_sensor.h"

namespace ddp::twin {

namespace {

class TwinEgo final : public EgoSource {
 public:
  TwinEgo(const planner::Path& path, const LocalisationSettings& localisation, std::uint64_t seed)
      : path_(path), settings_(localisation), localiser_(localisation, seed) {}

  Reading Sense(double now, const EgoTruth& truth, const planner::StackWatch& /*last*/) override {
    return {localiser_.Observe(now, truth.pose), path_.Project({truth.pose.x, truth.pose.y}).s};
  }
  void Mirror(World& /*world*/, const planner::StackWatch& /*watch*/,
              double /*steering*/) override {}
  std::string Describe() const override {
    return "odometry + localisation (" + settings_.Describe() + ")";
  }

 private:
  const planner::Path& path_;
  LocalisationSettings settings_;
  LocalisationSensor localiser_;
};

class RealCarEgo final : public EgoSource {
 public:
  // before the first tick the watch's ego_s is 0: progress counts from the start pose
  Reading Sense(double /*now*/, const EgoTruth& /*truth*/,
                const planner::StackWatch& last) override {
    return {std::nullopt, last.ego_s};
  }
  void Mirror(World& world, const planner::StackWatch& watch, double steering) override {
    world.PlaceEgo(watch.ego.pose, watch.ego.speed, steering);
  }
  // a real car has no twin truth to localise from
  std::string Describe() const override { return "odometry from the start pose"; }
};

}  // namespace

std::unique_ptr<EgoSource> MakeEgoSource(bool real_car, const planner::Path& path,
                                         const LocalisationSettings& localisation,
                                         std::uint64_t seed) {
  if (real_car) return std::make_unique<RealCarEgo>();
  return std::make_unique<TwinEgo>(path, localisation, seed);
}

}  // namespace ddp::twin
