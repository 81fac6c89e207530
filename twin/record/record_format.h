#pragma once

/// @file
/// The record of a run (`twin run --record FILE`, models/FORMATS.md §8, README "Record and
/// replay"): JSON lines, append-only. Line 1 is the header (format "ddplan-record", version
/// 1, the scenario's and car.yaml's text and the options that shape the stack); every later
/// line is one event with its time `t` (s, run time) and kind `e`: a VESC frame out or in, the
/// TickInput the stack got, the command it sent, a plan, the truth poses for drawing, and a
/// last "end" line once the run finished. Numbers are written so that they read back as the
/// same bits (nlohmann's shortest round-trip form; a non-finite one as the string "NaN",
/// "Infinity" or "-Infinity"): a replay's inputs are the run's.
///
/// This file holds the conversions of one line's values both ways; a line that does not read
/// throws InputError naming `where` (the file and line) and the field.

#include <cmath>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "bridge/core/drive_command.h"
#include "planner/geometry/pose2.h"
#include "planner/stack/autonomy_stack.h"
#include "planner/stack/stack_rates.h"

namespace ddp::twin {

inline constexpr const char* kRecordFormat = "ddplan-record";
inline constexpr int kRecordVersion = 1;

/// What a record's header keeps of its run: enough to rebuild the stack it had.
struct RecordHeader {
  std::string scenario_file;                  ///< as given to `twin run`, for messages
  std::string scenario_text;                  ///< the scenario file's whole text
  std::string car_text;                       ///< models/car.yaml's whole text
  std::optional<double> margin;               ///< --margin, when given
  std::map<std::string, std::string> truths;  ///< agent → the future it really followed
  std::string planner = "multi";              ///< planner::ToString of the planner
  std::string solver;                         ///< --solver as asked; empty: the default
  std::uint64_t seed = 0;                     ///< the observation noise's seed in effect
  planner::StackRates rates;                  ///< the loop's clocks
  std::string bridge = "memory";              ///< --bridge as BridgeSpec::ToString writes it
  std::string vesc_firmware;                  ///< --vesc-firmware; empty: car.yaml's
  std::optional<double> vesc_latency;         ///< --vesc-latency, when given
  bool perfect_localisation = false;
  bool realtime = false;
  std::vector<std::string> agents;  ///< the scenario's agents, in order
};

/// A number as a record writes it: itself when finite, else "NaN", "Infinity", "-Infinity".
template <class Json = nlohmann::json>
Json RecordNumber(double v) {
  if (std::isfinite(v)) return v;
  if (std::isnan(v)) return "NaN";
  return v > 0 ? "Infinity" : "-Infinity";
}
/// A record's number `key` of `object`; InputError "<where>: <key>: expected a number".
double ReadNumber(const nlohmann::json& object, const char* key, const std::string& where);

/// The header line, its keys in the order FORMATS.md lists them ("format" and "version" first).
nlohmann::ordered_json ToJson(const RecordHeader& header);
/// The header line's values; InputError naming the field for one missing or of a wrong type,
/// a format other than "ddplan-record", a version other than kRecordVersion.
RecordHeader HeaderFromJson(const nlohmann::json& line, const std::string& where);

/// The fields of an "input" line (localisation, odometry, observations; null: none).
nlohmann::json ToJson(const planner::TickInput& input);
/// An "input" line's TickInput (its `t` is `now`).
planner::TickInput TickInputFromJson(const nlohmann::json& line, const std::string& where);

/// A pose as {x, y, heading}.
nlohmann::json ToJson(const planner::Pose2& pose);
planner::Pose2 PoseFromJson(const nlohmann::json& object, const std::string& where);

/// A command line's {speed, steering}.
bridge::DriveCommand CommandFromJson(const nlohmann::json& line, const std::string& where);

/// Bytes as lower-case hex, two digits each.
std::string Hex(std::span<const std::uint8_t> bytes);

}  // namespace ddp::twin
