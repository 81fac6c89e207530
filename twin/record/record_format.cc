#include "twin/record/record_format.h"

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "twin/io/input_error.h"

namespace ddp::twin {

namespace {

using nlohmann::json;

// the member `key` of `object`; InputError when `object` is no object or lacks it
const json& Member(const json& object, const char* key, const std::string& where) {
  if (!object.is_object()) throw InputError(where + ": expected an object");
  const auto it = object.find(key);
  if (it == object.end()) throw InputError(where + ": " + key + ": missing");
  return *it;
}

std::string ReadString(const json& object, const char* key, const std::string& where) {
  const json& v = Member(object, key, where);
  if (!v.is_string()) throw InputError(where + ": " + key + ": expected a string");
  return v.get<std::string>();
}

bool ReadBool(const json& object, const char* key, const std::string& where) {
  const json& v = Member(object, key, where);
  if (!v.is_boolean()) throw InputError(where + ": " + key + ": expected true or false");
  return v.get<bool>();
}

// a number that may be null (not given)
std::optional<double> ReadOptionalNumber(const json& object, const char* key,
                                         const std::string& where) {
  if (Member(object, key, where).is_null()) return std::nullopt;
  return ReadNumber(object, key, where);
}

// the localisation fix {stamp, x, y, heading}, or null
std::optional<planner::LocalisationFix> FixFromJson(const json& v, const std::string& where) {
  if (v.is_null()) return std::nullopt;
  return planner::LocalisationFix{ReadNumber(v, "stamp", where), PoseFromJson(v, where)};
}

std::optional<bridge::Odometry> OdometryFromJson(const json& v, const std::string& where) {
  if (v.is_null()) return std::nullopt;
  bridge::Odometry o;
  o.stamp = ReadNumber(v, "stamp", where);
  o.speed = ReadNumber(v, "speed", where);
  o.steering = ReadNumber(v, "steering", where);
  o.yaw_rate = ReadNumber(v, "yaw_rate", where);
  o.x = ReadNumber(v, "x", where);
  o.y = ReadNumber(v, "y", where);
  o.yaw = ReadNumber(v, "yaw", where);
  return o;
}

std::optional<planner::AgentObservation> ObservationFromJson(const json& v,
                                                             const std::string& where) {
  if (v.is_null()) return std::nullopt;
  return planner::AgentObservation(ReadNumber(v, "t", where), ReadNumber(v, "x", where),
                                   ReadNumber(v, "y", where), ReadNumber(v, "speed", where),
                                   ReadOptionalNumber(v, "heading", where));
}

}  // namespace

double ReadNumber(const json& object, const char* key, const std::string& where) {
  const json& v = Member(object, key, where);
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) {
    const std::string& s = v.get_ref<const std::string&>();
    if (s == "NaN") return std::numeric_limits<double>::quiet_NaN();
    if (s == "Infinity") return std::numeric_limits<double>::infinity();
    if (s == "-Infinity") return -std::numeric_limits<double>::infinity();
  }
  throw InputError(where + ": " + key + ": expected a number");
}

using Ordered = nlohmann::ordered_json;

Ordered ToJson(const RecordHeader& h) {
  Ordered j;
  j["format"] = kRecordFormat;
  j["version"] = kRecordVersion;
  j["e"] = "header";
  j["t"] = 0.0;
  j["scenario"] = {{"file", h.scenario_file}, {"text", h.scenario_text}};
  j["car"] = {{"text", h.car_text}};
  j["margin"] = h.margin ? RecordNumber<Ordered>(*h.margin) : Ordered(nullptr);
  j["truths"] = h.truths;
  j["planner"] = h.planner;
  j["solver"] = h.solver;
  j["seed"] = h.seed;
  j["rates"] = {{"plan_rate_hz", RecordNumber<Ordered>(h.rates.plan_rate_hz)},
                {"track_rate_hz", RecordNumber<Ordered>(h.rates.track_rate_hz)},
                {"horizon_s", RecordNumber<Ordered>(h.rates.horizon_s)}};
  j["bridge"] = h.bridge;
  j["vesc"] = {{"firmware", h.vesc_firmware},
               {"actuation_latency_s",
                h.vesc_latency ? RecordNumber<Ordered>(*h.vesc_latency) : Ordered(nullptr)}};
  j["perfect_localisation"] = h.perfect_localisation;
  j["realtime"] = h.realtime;
  j["agents"] = h.agents;
  return j;
}

RecordHeader HeaderFromJson(const json& line, const std::string& where) {
  if (!line.is_object() || line.value("format", json()) != kRecordFormat) {
    throw InputError(where + ": format: not a ddplan record (expected \"" + kRecordFormat + "\")");
  }
  const json& version = Member(line, "version", where);
  if (!version.is_number_integer() || version.get<long long>() != kRecordVersion) {
    throw InputError(where + ": version: " + version.dump() + " is not supported (this twin " +
                     "reads version " + std::to_string(kRecordVersion) + ")");
  }
  RecordHeader h;
  const json& scenario = Member(line, "scenario", where);
  h.scenario_file = ReadString(scenario, "file", where + ": scenario");
  h.scenario_text = ReadString(scenario, "text", where + ": scenario");
  h.car_text = ReadString(Member(line, "car", where), "text", where + ": car");
  h.margin = ReadOptionalNumber(line, "margin", where);
  const json& truths = Member(line, "truths", where);
  if (!truths.is_object()) throw InputError(where + ": truths: expected an object");
  for (const auto& [agent, future] : truths.items()) {
    if (!future.is_string()) throw InputError(where + ": truths: " + agent + ": expected a string");
    h.truths[agent] = future.get<std::string>();
  }
  h.planner = ReadString(line, "planner", where);
  h.solver = ReadString(line, "solver", where);
  const json& seed = Member(line, "seed", where);
  if (!seed.is_number_unsigned()) throw InputError(where + ": seed: expected a whole number ≥ 0");
  h.seed = seed.get<std::uint64_t>();
  const json& rates = Member(line, "rates", where);
  h.rates.plan_rate_hz = ReadNumber(rates, "plan_rate_hz", where + ": rates");
  h.rates.track_rate_hz = ReadNumber(rates, "track_rate_hz", where + ": rates");
  h.rates.horizon_s = ReadNumber(rates, "horizon_s", where + ": rates");
  h.bridge = ReadString(line, "bridge", where);
  const json& vesc = Member(line, "vesc", where);
  h.vesc_firmware = ReadString(vesc, "firmware", where + ": vesc");
  h.vesc_latency = ReadOptionalNumber(vesc, "actuation_latency_s", where + ": vesc");
  h.perfect_localisation = ReadBool(line, "perfect_localisation", where);
  h.realtime = ReadBool(line, "realtime", where);
  const json& agents = Member(line, "agents", where);
  if (!agents.is_array()) throw InputError(where + ": agents: expected a list");
  for (const json& a : agents) {
    if (!a.is_string()) throw InputError(where + ": agents: expected names");
    h.agents.push_back(a.get<std::string>());
  }
  return h;
}

json ToJson(const planner::Pose2& pose) {
  return {{"x", RecordNumber(pose.x)},
          {"y", RecordNumber(pose.y)},
          {"heading", RecordNumber(pose.heading)}};
}

planner::Pose2 PoseFromJson(const json& object, const std::string& where) {
  return {ReadNumber(object, "x", where), ReadNumber(object, "y", where),
          ReadNumber(object, "heading", where)};
}

json ToJson(const planner::TickInput& in) {
  json j;
  if (in.localisation) {
    j["localisation"] = ToJson(in.localisation->pose);
    j["localisation"]["stamp"] = RecordNumber(in.localisation->stamp);
  } else {
    j["localisation"] = nullptr;
  }
  if (const std::optional<bridge::Odometry>& o = in.odometry) {
    j["odometry"] = {{"stamp", RecordNumber(o->stamp)},
                     {"speed", RecordNumber(o->speed)},
                     {"steering", RecordNumber(o->steering)},
                     {"yaw_rate", RecordNumber(o->yaw_rate)},
                     {"x", RecordNumber(o->x)},
                     {"y", RecordNumber(o->y)},
                     {"yaw", RecordNumber(o->yaw)}};
  } else {
    j["odometry"] = nullptr;
  }
  json observations = json::array();
  for (const std::optional<planner::AgentObservation>& o : in.observations) {
    if (!o) {
      observations.push_back(nullptr);
      continue;
    }
    observations.push_back({{"t", RecordNumber(o->t)},
                            {"x", RecordNumber(o->x)},
                            {"y", RecordNumber(o->y)},
                            {"speed", RecordNumber(o->speed)},
                            {"heading", o->heading ? RecordNumber(*o->heading) : json(nullptr)}});
  }
  j["observations"] = std::move(observations);
  return j;
}

planner::TickInput TickInputFromJson(const json& line, const std::string& where) {
  planner::TickInput in;
  in.now = ReadNumber(line, "t", where);
  in.localisation = FixFromJson(Member(line, "localisation", where), where + ": localisation");
  in.odometry = OdometryFromJson(Member(line, "odometry", where), where + ": odometry");
  const json& observations = Member(line, "observations", where);
  if (!observations.is_array()) throw InputError(where + ": observations: expected a list");
  for (std::size_t i = 0; i < observations.size(); ++i) {
    in.observations.push_back(
        ObservationFromJson(observations[i], where + ": observations[" + std::to_string(i) + "]"));
  }
  return in;
}

bridge::DriveCommand CommandFromJson(const json& line, const std::string& where) {
  return {ReadNumber(line, "speed", where), ReadNumber(line, "steering", where)};
}

std::string Hex(std::span<const std::uint8_t> bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string s;
  s.reserve(bytes.size() * 2);
  for (const std::uint8_t b : bytes) {
    s += kDigits[b >> 4];
    s += kDigits[b & 0xF];
  }
  return s;
}

}  // namespace ddp::twin
