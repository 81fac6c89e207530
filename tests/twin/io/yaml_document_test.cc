#include "twin/io/yaml_document.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include "tests/test_paths.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;

// The parse error LoadYamlDocument throws, as "line:column: message" (1-based), or "" if none.
std::string ErrorOf(const std::string& text) {
  try {
    LoadYamlDocument(text);
  } catch (const YAML::Exception& e) {
    return std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) + ": " + e.msg;
  }
  return "";
}

// Each of these makes yaml-cpp 0.7's YAML::LoadAll loop forever, appending null documents (the
// test binary's ctest timeout is what a regression would hit); here each is a parse error at the
// stray comma.
TEST(YamlDocumentTest, AStrayCommaIsAParseErrorNotAnEndlessRunOfDocuments) {
  EXPECT_EQ(ErrorOf(","), "1:1: unexpected ','");
  EXPECT_EQ(ErrorOf(",a"), "1:1: unexpected ','");
  EXPECT_EQ(ErrorOf("\n,\n"), "2:1: unexpected ','");
  EXPECT_EQ(ErrorOf("- a\n,\n"), "2:1: unexpected ','");  // the stall after a good document
  EXPECT_EQ(ErrorOf("a: 1\n...\n,"), "3:1: unexpected ','");
}

TEST(YamlDocumentTest, OneDocumentIsReadWhole) {
  const YamlDocument doc = LoadYamlDocument("a: 1\nb: [x, {c: 2}]\n");
  EXPECT_FALSE(doc.second_document.has_value());
  ASSERT_TRUE(doc.root.IsMap());
  EXPECT_EQ(doc.root["a"].Scalar(), "1");
  EXPECT_EQ(doc.root["b"][1]["c"].Scalar(), "2");
  EXPECT_FALSE(LoadYamlDocument("---\na: 1\n...\n").second_document.has_value());  // marked
}

TEST(YamlDocumentTest, ATextWithoutADocumentIsNull) {
  for (const char* text : {"", "# only a comment\n", "\n\n"}) {
    const YamlDocument doc = LoadYamlDocument(text);
    EXPECT_TRUE(doc.root.IsNull()) << text;
    EXPECT_FALSE(doc.second_document.has_value()) << text;
  }
}

TEST(YamlDocumentTest, ASecondDocumentIsReportedWhereItStarts) {
  const YamlDocument doc = LoadYamlDocument("a: 1\n---\nb: 2\n");
  ASSERT_TRUE(doc.second_document.has_value());
  EXPECT_EQ(doc.second_document->line, 1);  // the "---" (0-based line)
  EXPECT_EQ(doc.root["a"].Scalar(), "1");   // the first document is still the root
  EXPECT_TRUE(LoadYamlDocument("a: 1\n---\n").second_document.has_value());  // empty second
  EXPECT_TRUE(LoadYamlDocument("a: 1\n...\nb: 2\n").second_document.has_value());
}

TEST(YamlDocumentTest, ParseErrorsKeepTheirMark) {
  EXPECT_EQ(ErrorOf("a: [1, 2\n").rfind("2:", 0), 0u) << ErrorOf("a: [1, 2\n");
  EXPECT_NE(ErrorOf("a: 1\n]\n"), "");
  EXPECT_NE(ErrorOf("a: *nowhere\n"), "");      // an alias to no anchor
  EXPECT_NE(ErrorOf("a: 1\n---\nb: [\n"), "");  // in the second document too
  EXPECT_NE(ErrorOf(std::string(2000, '[') + std::string(2000, ']')), "");  // depth guard
}

// On every text LoadAll finishes on (the shipped scenarios, the car calibration, the fuzz seed
// corpus; its files without .yaml are reproducers LoadAll loops on), the result is LoadAll's: the
// same first document and whether there is a second.
TEST(YamlDocumentTest, AgreesWithLoadAllWhereLoadAllFinishes) {
  const fs::path src = ddp::test::SourceDir();
  std::vector<fs::path> files = {src / "models/car.yaml"};
  for (const fs::path& dir :
       {src / "models/scenarios", src / "tests/fuzz/corpus/scenario_parser"}) {
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().extension() == ".yaml") files.push_back(e.path());
    }
  }
  ASSERT_GE(files.size(), 6u);
  std::vector<std::string> texts;
  for (const fs::path& f : files) {
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    texts.push_back(ss.str());
  }
  for (const char* extra : {"a: 1\n---\nb: 2\n", "---\n---\n", "x\n...\n", "[1, 2]\n"}) {
    texts.push_back(extra);
  }
  for (const std::string& text : texts) {
    const std::vector<YAML::Node> all = YAML::LoadAll(text);
    const YamlDocument doc = LoadYamlDocument(text);
    EXPECT_EQ(doc.second_document.has_value(), all.size() > 1) << text.substr(0, 80);
    ASSERT_FALSE(all.empty()) << text.substr(0, 80);
    EXPECT_EQ(YAML::Dump(doc.root), YAML::Dump(all.front())) << text.substr(0, 80);
  }
}

}  // namespace
}  // namespace ddp::twin
