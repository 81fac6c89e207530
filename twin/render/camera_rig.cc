#include "twin/render/camera_rig.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ddp::twin::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;

double WrapPi(double a) { return std::remainder(a, 2.0 * kPi); }

// One exact step of length dt of the critically damped system x'' = -2ωx' - ω²(x - target)
// (ω = 1 / τ), the target held over the step: the same result however sim time is divided.
void CriticallyDamped(double target, double dt, double tau, double* x, double* rate) {
  const double w = 1.0 / tau, e = *x - target, c = *rate + w * e, decay = std::exp(-w * dt);
  *x = target + (e + c * dt) * decay;
  *rate = (*rate - w * c * dt) * decay;
}

// The distance from which a chase camera at `elevation_deg`, looking along `heading` at
// `lookat`, has the ground point p inside `fit` of its half-frame (the camera model of
// ProjectPoint): along the view a point ahead by a and aside by b sits at depth d + a·cos(el),
// b to the side and a·|sin(el)| up the picture.
double DistanceToFrame(const std::array<double, 2>& lookat, const std::array<double, 2>& p,
                       double heading, double elevation_deg, const CameraParams& c) {
  const double dx = p[0] - lookat[0], dy = p[1] - lookat[1];
  const double a = dx * std::cos(heading) + dy * std::sin(heading);
  const double b = -dx * std::sin(heading) + dy * std::cos(heading);
  const double el = elevation_deg / kDeg;
  const double tan_v = std::tan(0.5 * c.fovy_deg / kDeg) * c.fit, tan_h = tan_v * c.aspect;
  return std::max(std::abs(b) / tan_h, std::abs(a * std::sin(el)) / tan_v) - a * std::cos(el);
}

}  // namespace

std::optional<std::array<double, 2>> ProjectPoint(const CameraView& view, double fovy_deg,
                                                  int width, int height,
                                                  const std::array<double, 3>& p) {
  const double az = view.azimuth_deg / kDeg, el = view.elevation_deg / kDeg;
  // MuJoCo's free camera: forward from azimuth and elevation, up in the vertical plane
  const double f[3] = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  const double up[3] = {-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el)};
  const double right[3] = {f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2],
                           f[0] * up[1] - f[1] * up[0]};
  double v[3];
  for (int i = 0; i < 3; ++i) v[i] = p[i] - (view.lookat[i] - view.distance * f[i]);
  const double z = v[0] * f[0] + v[1] * f[1] + v[2] * f[2];
  if (z <= 0.0) return std::nullopt;
  const double x = v[0] * right[0] + v[1] * right[1] + v[2] * right[2];
  const double y = v[0] * up[0] + v[1] * up[1] + v[2] * up[2];
  const double tan_v = std::tan(0.5 * fovy_deg / kDeg);
  const double tan_h = tan_v * static_cast<double>(width) / height;
  return std::array<double, 2>{(1.0 + x / (z * tan_h)) * 0.5 * width,
                               (1.0 - y / (z * tan_v)) * 0.5 * height};
}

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

void CameraRig::Update(double x, double y, double z, double yaw, double t,
                       std::optional<std::array<double, 2>> focus) {
  const bool snap = !started_ || t < t_;
  if (snap) {
    heading_ = yaw;
    area_heading_ = yaw;
  } else {
    // exact first-order filter over the elapsed sim time: frame rate does not change it
    const double w = 1.0 - std::exp(-(t - t_) / params_.heading_time_constant_s);
    heading_ += w * WrapPi(yaw - heading_);
  }
  // the chase framing's target: the lookat halfway between the default point and the focus,
  // from as far back as keeps both the car and the focus in the frame
  std::array<double, 3> target{};
  if (mode_ == CameraMode::kChase && focus) {
    const double lead = params_.chase_lead;
    const std::array<double, 2> base = {x + lead * std::cos(heading_),
                                        y + lead * std::sin(heading_)};
    const std::array<double, 2> mid = {0.5 * (base[0] + (*focus)[0]),
                                       0.5 * (base[1] + (*focus)[1])};
    double d = params_.chase_distance;
    for (const std::array<double, 2>& p : {std::array<double, 2>{x, y}, *focus}) {
      d = std::max(d, DistanceToFrame(mid, p, heading_, params_.chase_elevation_deg, params_));
    }
    target = {mid[0] - base[0], mid[1] - base[1], d - params_.chase_distance};
  }
  for (int i = 0; i < 3; ++i) {
    if (snap) {
      frame_[i] = target[i];
      frame_rate_[i] = 0.0;
    } else {
      CriticallyDamped(target[i], t - t_, params_.focus_time_constant_s, &frame_[i],
                       &frame_rate_[i]);
    }
  }
  started_ = true;
  t_ = t;
  x_ = x;
  y_ = y;
  z_ = z;
}

CameraView CameraRig::View() const {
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
  CameraView v;
  v.lookat = {x_ + lead * std::cos(heading_) + frame_[0],
              y_ + lead * std::sin(heading_) + frame_[1], z_};
  v.distance = distance + frame_[2];
  v.azimuth_deg = WrapPi(azimuth) * kDeg;
  v.elevation_deg = elevation;
  if (mode_ == CameraMode::kTop && params_.top_area) {
    // the whole area from the start: its centre, from high enough for its extent along and
    // across the first heading (image up) to fit the frame
    const std::array<double, 4>& a = *params_.top_area;
    const double c = std::cos(area_heading_), s = std::sin(area_heading_);
    const double along = 0.5 * (std::abs(c * (a[2] - a[0])) + std::abs(s * (a[3] - a[1])));
    const double across = 0.5 * (std::abs(s * (a[2] - a[0])) + std::abs(c * (a[3] - a[1])));
    const double tan_v = std::tan(0.5 * params_.fovy_deg / kDeg);
    v.lookat = {0.5 * (a[0] + a[2]), 0.5 * (a[1] + a[3]), 0.0};
    // 0.95: the area's edges clear of the frame's (the camera is tilted 0.1° off vertical)
    v.distance = std::max({1.0, along / tan_v, across / (tan_v * params_.aspect)}) / 0.95;
    v.azimuth_deg = WrapPi(area_heading_) * kDeg;
  }
  return v;
}

void CameraRig::Apply(mjvCamera* camera) const {
  const CameraView v = View();
  camera->type = mjCAMERA_FREE;
  camera->fixedcamid = -1;
  camera->trackbodyid = -1;
  for (int i = 0; i < 3; ++i) camera->lookat[i] = v.lookat[i];
  camera->distance = v.distance;
  camera->azimuth = v.azimuth_deg;
  camera->elevation = v.elevation_deg;
}

}  // namespace ddp::twin::render
