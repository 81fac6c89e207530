#include "twin/render/camera_rig.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ddp::twin::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;

double WrapPi(double a) { return std::remainder(a, 2.0 * kPi); }

}  // namespace

const char* ToString(CameraMode mode) {
  switch (mode) {
    case CameraMode::kChase:
      return "chase";
    case CameraMode::kTop:
      return "top";
    case CameraMode::kSide:
      return "side";
  }
  return "?";
}

CameraMode ParseCameraMode(std::string_view name) {
  if (name == "chase") return CameraMode::kChase;
  if (name == "top") return CameraMode::kTop;
  if (name == "side") return CameraMode::kSide;
  throw std::invalid_argument("unknown camera '" + std::string(name) +
                              "' (expected chase, top or side)");
}

CameraRig::CameraRig(CameraMode mode, CameraParams params) : mode_(mode), params_(params) {}

void CameraRig::Update(double x, double y, double z, double yaw, double t) {
  if (!started_ || t < t_) {
    heading_ = yaw;
  } else {
    // exact first-order filter over the elapsed sim time: frame rate does not change it
    const double w = 1.0 - std::exp(-(t - t_) / params_.heading_time_constant_s);
    heading_ += w * WrapPi(yaw - heading_);
  }
  started_ = true;
  t_ = t;
  x_ = x;
  y_ = y;
  z_ = z;
}

void CameraRig::Apply(mjvCamera* camera) const {
  double lead = 0.0, distance = 0.0, elevation = 0.0, azimuth = heading_;
  switch (mode_) {
    case CameraMode::kChase:
      lead = params_.chase_lead;
      distance = params_.chase_distance;
      elevation = params_.chase_elevation_deg;
      break;
    case CameraMode::kTop:
      lead = params_.top_lead;
      distance = params_.top_distance;
      elevation = -89.9;  // -90 leaves the image's up direction undefined
      break;
    case CameraMode::kSide:
      lead = params_.side_lead;
      distance = params_.side_distance;
      elevation = params_.side_elevation_deg;
      azimuth = heading_ + 0.5 * kPi;  // looking left across the car: the car's right side
      break;
  }
  camera->type = mjCAMERA_FREE;
  camera->fixedcamid = -1;
  camera->trackbodyid = -1;
  camera->lookat[0] = x_ + lead * std::cos(heading_);
  camera->lookat[1] = y_ + lead * std::sin(heading_);
  camera->lookat[2] = z_;
  camera->distance = distance;
  camera->azimuth = WrapPi(azimuth) * kDeg;
  camera->elevation = elevation;
}

}  // namespace ddp::twin::render
