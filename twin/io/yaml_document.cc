#include "twin/io/yaml_document.h"

#include <yaml-cpp/eventhandler.h>

#include <sstream>
#include <vector>

namespace ddp::twin {
namespace {

// Keeps only where each document starts: the first pass checks that the text parses and counts
// its documents without building nodes.
class DocumentStarts : public YAML::EventHandler {
 public:
  const YAML::Mark& last() const { return last_; }

  void OnDocumentStart(const YAML::Mark& mark) override { last_ = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

 private:
  YAML::Mark last_;
};

// The byte the parser stopped at, for the message ("unexpected ','").
std::string TokenAt(const std::string& text, int pos) {
  if (pos < 0 || static_cast<std::size_t>(pos) >= text.size()) return "end of input";
  return "'" + std::string(1, text[static_cast<std::size_t>(pos)]) + "'";
}

}  // namespace

YamlDocument LoadYamlDocument(const std::string& text) {
  std::vector<YAML::Mark> starts;
  {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStarts handler;
    // three documents at most: the second proves there is more than one, the third tells a real
    // second document from the same unconsumed token answered again (a stall after the first)
    while (starts.size() < 3 && parser.HandleNextDocument(handler)) {
      if (!starts.empty() && handler.last().pos == starts.back().pos) {
        throw YAML::ParserException(handler.last(),
                                    "unexpected " + TokenAt(text, handler.last().pos));
      }
      starts.push_back(handler.last());
    }
  }
  YamlDocument doc;
  // YAML::Load reads the first document only (one HandleNextDocument, no loop)
  if (!starts.empty()) doc.root = YAML::Load(text);
  if (starts.size() > 1) doc.second_document = starts[1];
  return doc;
}

}  // namespace ddp::twin
