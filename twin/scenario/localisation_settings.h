#pragma once

/// @file
/// How a scenario says the ego is localised (its `localisation` block): the settings the
/// twin's localisation sensor (twin/sense/localisation_sensor.h) works with.

#include <string>

namespace ddp::twin {

/// The scenario's `localisation` block (models/scenarios/README.md).
struct LocalisationSettings {
  bool perfect = false;          ///< every tick, no noise, no latency: the physics' pose
  double rate_hz = 10.0;         ///< fixes per second
  double position_noise = 0.02;  ///< m, standard deviation per coordinate
  double heading_noise = 0.01;   ///< rad
  double latency_s = 0.05;       ///< from measurement to delivery

  /// One line for run metrics: "perfect" or "10 Hz, 0.02 m, 0.01 rad, 0.05 s latency".
  std::string Describe() const;
};

}  // namespace ddp::twin
