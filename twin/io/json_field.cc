#include "twin/io/json_field.h"

#include <stdexcept>
#include <string>

namespace ddp::twin {

const nlohmann::json& JsonField(const nlohmann::json& j, const char* name) {
  if (!j.is_object() || !j.contains(name)) {
    throw std::invalid_argument(std::string("missing field ") + name);
  }
  return j.at(name);
}

void RequireJsonFormat(const nlohmann::json& j, const char* format) {
  if (JsonField(j, "format") != format) {
    throw std::invalid_argument(std::string("format: expected '") + format + "'");
  }
}

nlohmann::json ToJson(const ShardSpec& shard) {
  return {{"index", shard.index}, {"count", shard.count}};
}

ShardSpec ShardSpecFromJson(const nlohmann::json& j) {
  const ShardSpec shard{JsonField(j, "index").get<int>(), JsonField(j, "count").get<int>()};
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count) {
    throw std::invalid_argument("shard: expected 0 <= index < count");
  }
  return shard;
}

}  // namespace ddp::twin
