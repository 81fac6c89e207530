#include "twin/scenario/localisation_settings.h"

#include <sstream>

namespace ddp::twin {

std::string LocalisationSettings::Describe() const {
  if (perfect) return "perfect";
  std::ostringstream s;
  s << rate_hz << " Hz, " << position_noise << " m, " << heading_noise << " rad, " << latency_s
    << " s latency";
  return s.str();
}

}  // namespace ddp::twin
