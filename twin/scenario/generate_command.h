#pragma once

/// @file
/// `twin generate FAMILY.yaml --count N --seed S --out DIR`: writes variants 0 .. N−1 of a
/// scenario family (twin/scenario/scenario_family.h) as DIR/NAME-0000.yaml ..., each named
/// like its file. Deterministic in (the family file's content, S). Every input is checked and
/// every variant generated and validated before anything is made; DIR must be new (its parent
/// existing) or an empty directory, and holds no input. DIR is written all or nothing
/// (twin/io/output_files' AddDirectory): filled as a staging folder beside it and renamed onto
/// it once every file is complete.

#include <ostream>
#include <string>

namespace ddp::twin {

/// The options as typed (validated by RunGenerate, so every message names its option).
struct GenerateRequest {
  std::string family;
  std::string count;
  std::string seed = "0";
  std::string out;
};

/// Validates the request (InputError naming the option), loads the family (InputError naming
/// the file and field), generates and writes the variants; prints the files written to `out`.
/// Returns 0.
int RunGenerate(const GenerateRequest& request, std::ostream& out);

}  // namespace ddp::twin
