#pragma once

/// @file
/// One YAML document from text, read with yaml-cpp's streaming parser so that no input can keep
/// it going. yaml-cpp 0.7 (Debian's) loops in YAML::LoadAll on a ',' outside any [ ] or { }
/// (upstream jbeder/yaml-cpp#1040, fixed after 0.8 by #1319): its document parser answers the
/// stray token with a null document without consuming it, so LoadAll appends null documents
/// until memory runs out. Found by tests/fuzz/scenario_parser_fuzz ("," alone is enough).

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>

namespace ddp::twin {

/// The first document of a YAML text, and where a second one starts if the text has one.
struct YamlDocument {
  YAML::Node root;  ///< null for a text without a document (empty, comments only)
  std::optional<YAML::Mark> second_document;
};

/// Parses `text` as YAML: at most three documents are looked at (enough to tell a second
/// document from a parser that no longer advances), each must parse, and a document that starts
/// where the one before it started (the parser made no progress) is a parse error at that mark.
/// Throws YAML::Exception (ParserException, DeepRecursion) with the mark of the fault.
YamlDocument LoadYamlDocument(const std::string& text);

}  // namespace ddp::twin
