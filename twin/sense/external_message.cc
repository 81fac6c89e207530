#include "twin/sense/external_message.h"

#include <cmath>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>

namespace ddp::twin {

namespace {

using nlohmann::json;

[[noreturn]] void Malformed(const std::string& what) {
  throw ExternalMessageError(DropReason::kMalformed, what);
}

// A required or optional number; a NaN or infinity (JSON's 1e999) is its own drop reason.
double Number(const json& j, const std::string& field) {
  if (!j.is_number()) Malformed(field + ": must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) {
    throw ExternalMessageError(DropReason::kNonFinite, field + ": must be a finite number");
  }
  return v;
}

double Required(const json& msg, const std::string& type, const char* key) {
  const auto it = msg.find(key);
  if (it == msg.end()) Malformed(type + "." + key + ": missing");
  return Number(*it, type + "." + key);
}

std::optional<double> Optional(const json& msg, const std::string& type, const char* key) {
  const auto it = msg.find(key);
  if (it == msg.end()) return std::nullopt;
  return Number(*it, type + "." + key);
}

// A row-major N×N covariance: N² finite numbers, symmetric (to rounding), variances ≥ 0.
template <std::size_t N>
std::optional<std::array<double, N * N>> Covariance(const json& msg, const std::string& type) {
  const auto it = msg.find("cov");
  if (it == msg.end()) return std::nullopt;
  const std::string field = type + ".cov";
  if (!it->is_array() || it->size() != N * N) {
    Malformed(field + ": must be an array of " + std::to_string(N * N) + " numbers (row-major " +
              std::to_string(N) + "x" + std::to_string(N) + ")");
  }
  std::array<double, N * N> c{};
  for (std::size_t k = 0; k < N * N; ++k) {
    c[k] = Number((*it)[k], field + "[" + std::to_string(k) + "]");
  }
  for (std::size_t i = 0; i < N; ++i) {
    if (c[i * N + i] < 0.0) Malformed(field + ": a variance (the diagonal) is negative");
    for (std::size_t j = i + 1; j < N; ++j) {
      const double a = c[i * N + j], b = c[j * N + i];
      if (std::abs(a - b) > 1e-9 * std::max({1.0, std::abs(a), std::abs(b)})) {
        Malformed(field + ": must be symmetric");
      }
    }
  }
  return c;
}

// Strict: a key the format does not have is a typo or another version, never ignored.
void OnlyKeys(const json& msg, const std::string& type, const std::set<std::string>& allowed) {
  for (const auto& [key, value] : msg.items()) {
    if (allowed.count(key) == 0) Malformed(type + "." + key + ": not a field of a " + type);
  }
}

ExternalFix ParseFix(const json& msg) {
  const std::string t = "fix";
  OnlyKeys(msg, t, {"v", "type", "stamp", "x", "y", "yaw", "speed", "cov"});
  ExternalFix f;
  f.stamp = Required(msg, t, "stamp");
  f.pose = {Required(msg, t, "x"), Required(msg, t, "y"), Required(msg, t, "yaw")};
  f.speed = Optional(msg, t, "speed");
  f.covariance = Covariance<3>(msg, t);
  return f;
}

ExternalTrack ParseTrack(const json& msg) {
  const std::string t = "track";
  OnlyKeys(msg, t, {"v", "type", "id", "stamp", "x", "y", "heading", "vx", "vy", "cov"});
  ExternalTrack k;
  const auto id = msg.find("id");
  if (id == msg.end()) Malformed("track.id: missing");
  if (!id->is_string() || id->get_ref<const std::string&>().empty()) {
    Malformed("track.id: must be a non-empty string (the scenario agent's name)");
  }
  k.id = id->get<std::string>();
  k.stamp = Required(msg, t, "stamp");
  k.x = Required(msg, t, "x");
  k.y = Required(msg, t, "y");
  k.heading = Required(msg, t, "heading");
  k.vx = Required(msg, t, "vx");
  k.vy = Required(msg, t, "vy");
  k.covariance = Covariance<4>(msg, t);
  return k;
}

}  // namespace

bool ExternalFix::operator==(const ExternalFix& o) const {
  return stamp == o.stamp && pose.x == o.pose.x && pose.y == o.pose.y &&
         pose.heading == o.pose.heading && speed == o.speed && covariance == o.covariance;
}

bool ExternalTrack::operator==(const ExternalTrack& o) const {
  return id == o.id && stamp == o.stamp && x == o.x && y == o.y && heading == o.heading &&
         vx == o.vx && vy == o.vy && covariance == o.covariance;
}

ExternalMessageError::ExternalMessageError(DropReason reason, const std::string& what)
    : planner::InputError("datagram: " + what), reason_(reason) {}

ExternalMessage ParseExternalMessage(std::string_view line) {
  // a long line is refused before parsing: the parser's time and memory stay bounded
  if (line.size() > kMaxDatagramBytes) {
    throw ExternalMessageError(DropReason::kOversized,
                               "longer than " + std::to_string(kMaxDatagramBytes) + " bytes");
  }
  json msg;
  try {
    msg = json::parse(line);
  } catch (const json::out_of_range& e) {
    // JSON has no NaN or infinity; a number past the double range (1e999) is what stands for
    // one, and the parser refuses it (out_of_range.406) before any field is read
    if (e.id == 406) {
      throw ExternalMessageError(DropReason::kNonFinite,
                                 "a number is not finite (past the double range)");
    }
    Malformed("not a JSON value");
  } catch (const json::exception&) {
    Malformed("not a JSON value");
  }
  if (!msg.is_object()) Malformed("must be a JSON object");
  const auto v = msg.find("v");
  if (v == msg.end()) Malformed("v: missing (the format's version, 1)");
  if (!v->is_number_integer() && !v->is_number_unsigned()) Malformed("v: must be 1");
  if (v->get<std::int64_t>() != kExternalFormatVersion) {
    Malformed("v: version " + v->dump() + " is not supported (1 is)");
  }
  const auto type = msg.find("type");
  if (type == msg.end()) Malformed("type: missing (fix or track)");
  if (type->is_string() && type->get_ref<const std::string&>() == "fix") return ParseFix(msg);
  if (type->is_string() && type->get_ref<const std::string&>() == "track") return ParseTrack(msg);
  Malformed("type: must be \"fix\" or \"track\"");
}

std::string FormatExternalMessage(const ExternalMessage& message) {
  json j;
  if (const auto* f = std::get_if<ExternalFix>(&message)) {
    j = {{"v", kExternalFormatVersion},
         {"type", "fix"},
         {"stamp", f->stamp},
         {"x", f->pose.x},
         {"y", f->pose.y},
         {"yaw", f->pose.heading}};
    if (f->speed) j["speed"] = *f->speed;
    if (f->covariance) j["cov"] = *f->covariance;
  } else {
    const auto& k = std::get<ExternalTrack>(message);
    j = {{"v", kExternalFormatVersion},
         {"type", "track"},
         {"id", k.id},
         {"stamp", k.stamp},
         {"x", k.x},
         {"y", k.y},
         {"heading", k.heading},
         {"vx", k.vx},
         {"vy", k.vy}};
    if (k.covariance) j["cov"] = *k.covariance;
  }
  return j.dump();  // nlohmann writes the shortest text that reads back as the same double
}

std::vector<std::string_view> DatagramLines(std::string_view datagram) {
  std::vector<std::string_view> lines;
  while (!datagram.empty()) {
    const std::size_t nl = datagram.find('\n');
    std::string_view line = datagram.substr(0, nl);
    datagram.remove_prefix(nl == std::string_view::npos ? datagram.size() : nl + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") != std::string_view::npos) lines.push_back(line);
  }
  return lines;
}

}  // namespace ddp::twin
