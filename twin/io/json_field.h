#pragma once

/// @file
/// Reading back the JSON files the twin writes itself (a report's or a sweep's shard record):
/// a missing field is a std::invalid_argument naming it, which the reader turns into an
/// InputError naming the file.

#include <nlohmann/json.hpp>

#include "twin/io/shard_spec.h"

namespace ddp::twin {

/// j[name]; throws std::invalid_argument "missing field NAME" when j is no object or lacks it.
const nlohmann::json& JsonField(const nlohmann::json& j, const char* name);

/// Throws std::invalid_argument unless j["format"] is `format` (the file's kind and version).
void RequireJsonFormat(const nlohmann::json& j, const char* format);

/// {"index": I, "count": N}.
nlohmann::json ToJson(const ShardSpec& shard);

/// Reads ToJson(ShardSpec) back; throws std::invalid_argument unless 0 <= index < count.
ShardSpec ShardSpecFromJson(const nlohmann::json& j);

}  // namespace ddp::twin
