#pragma once

/// @file
/// The datagrams of localisation and traffic from outside (README "Localisation and traffic
/// from outside", FORMATS.md §9): JSON lines over UDP, version 1. Each line of a datagram is
/// one message, a localisation fix of the ego or a track of one agent:
///
///   {"v":1,"type":"fix","stamp":2.40,"x":3.1,"y":-0.3,"yaw":0.01,"speed":1.5,"cov":[9]}
///   {"v":1,"type":"track","id":"ped","stamp":2.40,"x":5,"y":0.7,"heading":-1.57,
///    "vx":0,"vy":-1,"cov":[16]}
///
/// Parsing is strict (every field checked, no unknown ones) and free of MuJoCo and sockets:
/// this is the real car's path too, and the fuzz target's (tests/fuzz/external_message_fuzz).

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "planner/core/input_error.h"
#include "planner/geometry/pose2.h"
#include "twin/sense/input_counters.h"

namespace ddp::twin {

/// The longest datagram taken (bytes): one that fits an Ethernet frame unfragmented (1500 less
/// the IPv4 and UDP headers, rounded down), so a sender on a real network loses none to
/// reassembly. A longer one is dropped whole (DropReason::kOversized).
inline constexpr std::size_t kMaxDatagramBytes = 1400;

/// The format's version, the "v" of every message.
inline constexpr int kExternalFormatVersion = 1;

/// A localisation fix of the ego's rear axle (map frame), as a motion-capture system or a
/// localiser reports it.
struct ExternalFix {
  double stamp = 0.0;           ///< s on the run clock, when the pose was measured
  planner::Pose2 pose;          ///< x, y (m), yaw (rad, the "yaw" field)
  std::optional<double> speed;  ///< m/s along the heading, if the source measures it
  /// Row-major 3×3 over (x, y, yaw): symmetric, diagonal ≥ 0; if given.
  std::optional<std::array<double, 9>> covariance;
  bool operator==(const ExternalFix&) const;
};

/// A track of one agent: its pose and velocity (map frame) at a time.
struct ExternalTrack {
  std::string id;  ///< the scenario agent's name it is matched to
  double stamp = 0.0;
  double x = 0.0, y = 0.0, heading = 0.0;  ///< m, m, rad
  double vx = 0.0, vy = 0.0;               ///< m/s
  /// Row-major 4×4 over (x, y, vx, vy): symmetric, diagonal ≥ 0; if given.
  std::optional<std::array<double, 16>> covariance;
  bool operator==(const ExternalTrack&) const;
};

using ExternalMessage = std::variant<ExternalFix, ExternalTrack>;

/// A message that is not one of the format's: what() names the field ("track.vx: must be a
/// finite number"); reason() is how the drop is counted (malformed, oversized or non_finite).
class ExternalMessageError : public planner::InputError {
 public:
  ExternalMessageError(DropReason reason, const std::string& what);
  DropReason reason() const { return reason_; }

 private:
  DropReason reason_;
};

/// One message from one line (no newline). Throws ExternalMessageError.
ExternalMessage ParseExternalMessage(std::string_view line);

/// The line of a message (no newline), the inverse of ParseExternalMessage: numbers written so
/// they read back bit for bit.
std::string FormatExternalMessage(const ExternalMessage& message);

/// The lines of a datagram that hold something: split at '\n', a trailing '\r' dropped, blank
/// lines skipped.
std::vector<std::string_view> DatagramLines(std::string_view datagram);

}  // namespace ddp::twin
