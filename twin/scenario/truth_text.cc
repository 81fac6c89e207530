#include "twin/scenario/truth_text.h"

namespace ddp::twin {

std::string TruthText(const std::map<std::string, std::string>& truth) {
  std::string s;
  for (const auto& [agent, future] : truth) s += (s.empty() ? "" : ",") + agent + "=" + future;
  return s.empty() ? "-" : s;
}

}  // namespace ddp::twin
