#pragma once

/// @file
/// The errors of the VESC codec: a payload that does not say what its command id promises,
/// and a firmware whose GET_VALUES layout this codec does not know.

#include <stdexcept>

namespace ddp::bridge {

/// A payload that cannot be read as the message its id names (too short, wrong id).
class VescProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A firmware version whose GET_VALUES layout is not known here (vesc-protocol.md lists the
/// layouts by version; reading another version's bytes would put every field in the wrong
/// place, as the public ROS 1 driver does).
class VescUnsupportedFirmware : public VescProtocolError {
 public:
  using VescProtocolError::VescProtocolError;
};

}  // namespace ddp::bridge
