#include "twin/record/record_reader.h"

#include <cstddef>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>

#include "twin/io/input_error.h"

namespace ddp::twin {

namespace {

using nlohmann::json;

// the whole number `key` of `line`
std::int64_t ReadTick(const json& line, const std::string& where) {
  const auto it = line.find("tick");
  if (it == line.end() || !it->is_number_integer()) {
    throw InputError(where + ": tick: expected a whole number");
  }
  return it->get<std::int64_t>();
}

void ReadTruth(const json& line, const std::string& where, Record& r) {
  RecordTruth s;
  s.t = ReadNumber(line, "t", where);
  const auto ego = line.find("ego");
  if (ego == line.end()) throw InputError(where + ": ego: missing");
  s.ego = PoseFromJson(*ego, where + ": ego");
  s.ego_speed = ReadNumber(*ego, "speed", where + ": ego");
  s.ego_steering = ReadNumber(*ego, "steering", where + ": ego");
  const auto agents = line.find("agents");
  if (agents == line.end() || !agents->is_array()) {
    throw InputError(where + ": agents: expected a list");
  }
  if (agents->size() != r.header.agents.size()) {
    throw InputError(where + ": agents: " + std::to_string(agents->size()) +
                     " poses for the header's " + std::to_string(r.header.agents.size()) +
                     " agents");
  }
  for (std::size_t i = 0; i < agents->size(); ++i) {
    s.agents.push_back(PoseFromJson((*agents)[i], where + ": agents[" + std::to_string(i) + "]"));
  }
  r.truth.push_back(std::move(s));
}

// one event line (after the header) into `r`
void ReadEvent(const json& line, const std::string& where, std::int64_t number, Record& r) {
  if (r.ended) throw InputError(where + ": a line after the record's end line");
  const auto kind_it = line.find("e");
  if (kind_it == line.end() || !kind_it->is_string()) {
    throw InputError(where + ": e: expected the event's kind");
  }
  const std::string& kind = kind_it->get_ref<const std::string&>();
  ReadNumber(line, "t", where);  // every event has its time
  if (kind == "input") {
    const std::int64_t tick = ReadTick(line, where);
    if (tick != static_cast<std::int64_t>(r.ticks.size())) {
      throw InputError(where + ": tick: " + std::to_string(tick) + " where tick " +
                       std::to_string(r.ticks.size()) + " comes next");
    }
    RecordTick t;
    t.line = number;
    t.input = TickInputFromJson(line, where);
    if (t.input.observations.size() != r.header.agents.size() && !t.input.observations.empty()) {
      throw InputError(where + ": observations: " + std::to_string(t.input.observations.size()) +
                       " for the header's " + std::to_string(r.header.agents.size()) + " agents");
    }
    r.ticks.push_back(std::move(t));
  } else if (kind == "command") {
    const std::int64_t tick = ReadTick(line, where);
    if (r.ticks.empty() || tick != static_cast<std::int64_t>(r.ticks.size()) - 1 ||
        r.ticks.back().command) {
      throw InputError(where + ": tick: a command for tick " + std::to_string(tick) +
                       " without its input line before it");
    }
    r.ticks.back().command = CommandFromJson(line, where);
    r.ticks.back().command_line = number;
  } else if (kind == "frame") {
    const auto dir = line.find("dir");
    const auto hex = line.find("hex");
    if (dir == line.end() || (*dir != "out" && *dir != "in")) {
      throw InputError(where + ": dir: expected \"out\" or \"in\"");
    }
    if (hex == line.end() || !hex->is_string())
      throw InputError(where + ": hex: expected a string");
    ++(*dir == "out" ? r.frames_out : r.frames_in);
  } else if (kind == "plan") {
    if (!line.contains("plan") || !line["plan"].is_object()) {
      throw InputError(where + ": plan: expected an object");
    }
    ++r.plans;
  } else if (kind == "truth") {
    ReadTruth(line, where, r);
  } else if (kind == "end") {
    r.ended = true;
  } else if (kind == "header") {
    throw InputError(where + ": a second header");
  }
  // another kind: a later writer's addition, skipped
}

}  // namespace

Record ParseRecord(const std::string& text, const std::string& label) {
  Record r;
  std::size_t pos = 0;
  std::int64_t number = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    ++number;
    if (nl == std::string::npos) {  // no newline: the last line, cut by a killed run
      r.cut_bytes = static_cast<std::int64_t>(text.size() - pos);
      break;
    }
    const std::string_view body(text.data() + pos, nl - pos);
    pos = nl + 1;
    const std::string where = label + ": line " + std::to_string(number);
    const json line = json::parse(body, nullptr, false);
    if (line.is_discarded()) throw InputError(where + ": not a JSON line");
    if (!line.is_object()) throw InputError(where + ": expected a JSON object");
    if (number == 1) {
      r.header = HeaderFromJson(line, where);
    } else {
      ReadEvent(line, where, number, r);
    }
    r.lines = number;
  }
  if (r.lines == 0) {
    throw InputError(label + ": " +
                     (r.cut_bytes > 0 ? "its header line is cut: nothing to replay"
                                      : "empty: not a ddplan record"));
  }
  return r;
}

Record ReadRecord(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError(file.string() + ": cannot be read");
  return ParseRecord(s.str(), file.string());
}

}  // namespace ddp::twin
