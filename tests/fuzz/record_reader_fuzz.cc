// libFuzzer target for the record reader (twin::ParseRecord, FORMATS.md §8, README "Record and
// replay"): the bytes are a record file.
//
// Oracles beyond "no crash, no sanitizer report":
//  - the reader either returns a record or throws InputError whose message starts with the
//    file label (nothing else escapes: an uncaught exception aborts, which libFuzzer reports);
//  - a returned record keeps what record_reader.h promises: ticks numbered in order, each
//    command's line after its input's, observations per tick none or one per header agent,
//    truth poses one per header agent, a cut last line only at the end of the text;
//  - reading is deterministic (the same text gives the same record).

#include <cstddef>
#include <cstdint>
#include <string>

#include "twin/io/input_error.h"
#include "twin/record/record_reader.h"

namespace {

namespace tw = ddp::twin;

constexpr const char* kLabel = "fuzz.rec";

void Check(bool ok) {
  if (!ok) __builtin_trap();
}

void CheckRecord(const tw::Record& r, const std::string& text) {
  Check(r.lines >= 1);
  Check(r.cut_bytes >= 0 && static_cast<std::size_t>(r.cut_bytes) <= text.size());
  Check(r.cut_bytes == 0 || text.back() != '\n');
  const std::size_t agents = r.header.agents.size();
  std::int64_t previous = 1;
  for (const tw::RecordTick& t : r.ticks) {
    Check(t.line > previous && t.line <= r.lines);
    Check(t.input.observations.empty() || t.input.observations.size() == agents);
    if (t.command) Check(t.command_line > t.line && t.command_line <= r.lines);
    previous = t.command ? t.command_line : t.line;
  }
  for (const tw::RecordTruth& s : r.truth) Check(s.agents.size() == agents);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const tw::Record r = tw::ParseRecord(text, kLabel);
    CheckRecord(r, text);
    const tw::Record again = tw::ParseRecord(text, kLabel);
    Check(again.lines == r.lines && again.ticks.size() == r.ticks.size() &&
          again.cut_bytes == r.cut_bytes && again.ended == r.ended);
  } catch (const tw::InputError& e) {
    const std::string what = e.what();
    Check(what.rfind(std::string(kLabel) + ":", 0) == 0);
  }
  return 0;
}
