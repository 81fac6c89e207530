#include "twin/record/record_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <span>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>

#include "twin/io/input_error.h"
#include "twin/io/output_files.h"

namespace ddp::twin {

using nlohmann::json;

namespace {

// a file's whole text, as the record keeps it
std::string TextOf(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  if (!in || in.bad()) throw InputError(file.string() + ": cannot be read for --record");
  return s.str();
}

}  // namespace

RecordHeader RecordHeaderFor(const std::filesystem::path& scenario_file, const Scenario& sc,
                             const EpisodeOptions& opt, std::optional<double> margin,
                             const std::string& firmware, const std::filesystem::path& models_dir) {
  RecordHeader h;
  h.scenario_file = scenario_file.string();
  h.scenario_text = TextOf(scenario_file);
  h.car_text = TextOf(models_dir / "car.yaml");
  h.margin = margin;
  h.truths = sc.TruthMap();
  h.planner = planner::ToString(opt.planner);
  h.solver = opt.solver;
  h.seed = opt.seed ? *opt.seed : sc.seed.value_or(0);
  h.rates = opt.rates;
  h.bridge = opt.bridge.ToString();
  h.vesc_firmware = firmware;
  h.vesc_latency = opt.vesc.actuation_latency;
  h.perfect_localisation = opt.perfect_localisation;
  h.realtime = opt.realtime;
  for (const ScenarioAgent& a : sc.agents) h.agents.push_back(a.name);
  return h;
}

RecordWriter::RecordWriter(std::filesystem::path path, const RecordHeader& header)
    : path_(std::move(path)) {
  // O_EXCL: a record is evidence of a run; a second run never replaces it
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    const int e = errno;
    throw OutputPathError("--record " + path_.string() + ": " +
                          (e == EEXIST ? std::string("exists (a record is never overwritten: "
                                                     "remove it or choose another name)")
                                       : std::strerror(e)));
  }
  try {
    WriteText(ToJson(header).dump());
  } catch (const nlohmann::json::exception&) {  // a replay needs the files' exact text
    Discard();
    throw OutputPathError("--record " + path_.string() + ": the scenario file (" +
                          header.scenario_file + ") or car.yaml is not UTF-8 text");
  }
  if (error_) {
    Discard();
    throw OutputPathError(*error_);
  }
}

void RecordWriter::Discard() {
  ::close(fd_);
  fd_ = -1;
  std::error_code ignored;
  std::filesystem::remove(path_, ignored);
}

RecordWriter::~RecordWriter() {
  if (fd_ >= 0) ::close(fd_);
  // a run that never ticked has nothing to replay: no record rather than a header alone
  if (!ended_ && ticks_ == 0) {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
}

void RecordWriter::WriteText(const std::string& line) {
  if (error_ || fd_ < 0) return;
  // one write(2) of the whole line: a killed run cuts at most its last line
  const std::string text = line + "\n";
  std::span<const char> rest(text);
  while (!rest.empty()) {
    const ssize_t n = ::write(fd_, rest.data(), rest.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error_ = "--record " + path_.string() + ": writing line " + std::to_string(lines_ + 1) +
               " failed: " + (n < 0 ? std::strerror(errno) : "nothing written");
      return;
    }
    rest = rest.subspan(static_cast<std::size_t>(n));
  }
  ++lines_;
}

void RecordWriter::WriteTruth(const World& world, double t) {
  const EgoTruth ego = world.Ego();
  json agents = json::array();
  for (int i = 0; i < world.agent_count(); ++i) agents.push_back(ToJson(world.AgentPose(i)));
  json ego_j = ToJson(ego.pose);
  ego_j["speed"] = RecordNumber(ego.speed);
  ego_j["steering"] = RecordNumber(ego.steering);
  Write({{"e", "truth"}, {"t", RecordNumber(t)}, {"ego", ego_j}, {"agents", agents}});
}

void RecordWriter::Attach(EpisodeOptions* episode) {
  auto frame = std::move(episode->on_frame);
  episode->on_frame = [this, frame](bridge::TransportTap::Direction d,
                                    std::span<const std::uint8_t> bytes, double t) {
    if (frame) frame(d, bytes, t);
    Write({{"e", "frame"},
           {"t", RecordNumber(t)},
           {"dir", d == bridge::TransportTap::Direction::kOut ? "out" : "in"},
           {"hex", Hex(bytes)}});
  };
  auto input = std::move(episode->on_input);
  episode->on_input = [this, input](const planner::TickInput& in, double now) {
    if (input) input(in, now);
    json line = ToJson(in);
    line["e"] = "input";
    line["t"] = RecordNumber(now);
    line["tick"] = ticks_++;
    Write(line);
  };
  auto stack = std::move(episode->on_stack);
  episode->on_stack = [this, stack](const planner::AutonomyStack& s, double t) {
    if (stack) stack(s, t);
    const bridge::DriveCommand& c = s.watch().command;
    Write({{"e", "command"},
           {"t", RecordNumber(t)},
           {"tick", ticks_ - 1},
           {"speed", RecordNumber(c.speed)},
           {"steering", RecordNumber(c.steering)}});
  };
  auto plan = std::move(episode->on_plan);
  episode->on_plan = [this, plan](const json& p, double t) {
    if (plan) plan(p, t);
    Write({{"e", "plan"}, {"t", RecordNumber(t)}, {"tick", ticks_ - 1}, {"plan", p}});
  };
  auto step = std::move(episode->on_step);
  episode->on_step = [this, step](const World& world, double t) {
    if (step) step(world, t);
    if (!started_) WriteTruth(world, t);
    started_ = true;
  };
  auto tick = std::move(episode->on_tick);
  episode->on_tick = [this, tick](const World& world, double t) {
    if (tick) tick(world, t);
    WriteTruth(world, t);
  };
}

void RecordWriter::End(const RunMetrics& m) {
  Write({{"e", "end"},
         {"t", RecordNumber(m.sim_time_s)},
         {"ticks", ticks_},
         {"link_lost", m.link_lost ? json(*m.link_lost) : json(nullptr)}});
  ended_ = true;
}

}  // namespace ddp::twin
