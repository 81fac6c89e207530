// Outputs all or nothing (twin/io/output_files.h): paths checked before anything is written,
// temporaries with unique names beside the targets (a user's NAME.tmp is never touched), and
// nothing renamed into place unless every output was written.

#include "twin/io/output_files.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;

class OutputFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) /
           ("output_files_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The names in the test's directory.
  std::set<std::string> Listing() const {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.insert(e.path().filename().string());
    return names;
  }
  static std::string Read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // The OutputPathError message of f ("" if none).
  static std::string PathErrorOf(const std::function<void()>& f) {
    try {
      f();
    } catch (const OutputPathError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(OutputFilesTest, WritesEveryOutputOnCommitAndNothingBefore) {
  std::ofstream(dir_ / "log.jsonl") << "old log\n";
  OutputFiles out;
  out.Add("--json", dir_ / "m.json");
  out.Add("--log", dir_ / "log.jsonl");
  out.Begin();
  out.Stream("--json") << "{}\n";
  out.Stream("--log") << "line\n";
  // before Commit: the targets are as they were, the temporaries hidden beside them
  EXPECT_FALSE(fs::exists(dir_ / "m.json"));
  EXPECT_EQ(Read(dir_ / "log.jsonl"), "old log\n");
  const fs::path tmp = out.TemporaryOf("--json");
  EXPECT_EQ(tmp.parent_path(), fs::canonical(dir_));
  EXPECT_EQ(tmp.filename().string().rfind(".m.json.tmp-", 0), 0u) << tmp;
  out.Commit();
  EXPECT_EQ(Read(dir_ / "m.json"), "{}\n");
  EXPECT_EQ(Read(dir_ / "log.jsonl"), "line\n");
  EXPECT_EQ(Listing(), (std::set<std::string>{"m.json", "log.jsonl"}));
}

TEST_F(OutputFilesTest, WithoutCommitNothingIsWrittenAndNoTemporaryStays) {
  {
    OutputFiles out;
    out.Add("--json", dir_ / "m.json");
    out.Begin();
    out.Stream("--json") << "half";
    // the run fails here: the set goes out of scope uncommitted
  }
  EXPECT_TRUE(Listing().empty());
}

TEST_F(OutputFilesTest, AUsersTmpFileIsNeverTouched) {
  std::ofstream(dir_ / "m.json.tmp") << "mine";
  OutputFiles out;
  out.Add("--json", dir_ / "m.json");
  out.Begin();
  EXPECT_NE(out.TemporaryOf("--json").filename(), "m.json.tmp");
  out.Stream("--json") << "{}";
  out.Commit();
  EXPECT_EQ(Read(dir_ / "m.json.tmp"), "mine");
  EXPECT_EQ(Listing(), (std::set<std::string>{"m.json", "m.json.tmp"}));
}

TEST_F(OutputFilesTest, TwoSetsGetDifferentTemporaries) {
  OutputFiles a, b;
  a.Add("--json", dir_ / "m.json");
  b.Add("--json", dir_ / "m.json");
  a.Begin();
  b.Begin();
  EXPECT_NE(a.TemporaryOf("--json"), b.TemporaryOf("--json"));
}

TEST_F(OutputFilesTest, BadPathsAreRefusedBeforeAnythingIsWritten) {
  fs::create_directories(dir_ / "existing_dir");
  std::ofstream(dir_ / "a_file") << "x";
  OutputFiles out;
  const std::string d = dir_.string();
  EXPECT_EQ(PathErrorOf([&] { out.Add("--json", dir_ / "existing_dir"); }),
            "--json " + d + "/existing_dir: is a directory");
  EXPECT_EQ(PathErrorOf([&] { out.Add("--log", dir_ / "nodir" / "x.jsonl"); }),
            "--log " + d + "/nodir/x.jsonl: no directory " + d + "/nodir");
  EXPECT_EQ(PathErrorOf([&] { out.Add("--log", dir_ / "a_file" / "x.jsonl"); }),
            "--log " + d + "/a_file/x.jsonl: no directory " + d + "/a_file");
  EXPECT_EQ(PathErrorOf([&] { out.Add("--json", "/dev/null"); }),
            "--json /dev/null: exists and is not a regular file");
  EXPECT_EQ(PathErrorOf([&] { out.Add("--json", dir_ / "sub/"); }),
            "--json " + d + "/sub/: names a directory, not a file");
  EXPECT_EQ(PathErrorOf([&] { out.Add("--json", ""); }), "--json: no path given");
  EXPECT_EQ(PathErrorOf([&] { out.Reserve("--frames", dir_ / "a_file", true); }),
            "--frames " + d + "/a_file: exists and is not a directory");
  EXPECT_EQ(PathErrorOf([&] { out.Reserve("--media", dir_ / "new" / "deeper", true); }), "");
  EXPECT_EQ(Listing(), (std::set<std::string>{"existing_dir", "a_file"}));
}

TEST_F(OutputFilesTest, TwoOutputsOnOneFileAreRefused) {
  OutputFiles out;
  out.Add("--json", dir_ / "x");
  const std::string d = dir_.string();
  EXPECT_EQ(PathErrorOf([&] { out.Add("--log", dir_ / "x"); }),
            "--log " + d + "/x: the same file as --json " + d + "/x");
  EXPECT_EQ(PathErrorOf([&] { out.Add("--log", dir_ / "." / "x"); }),
            "--log " + d + "/./x: the same file as --json " + d + "/x");
  fs::create_symlink(dir_ / "x", dir_ / "link");  // a link to it is the same file
  EXPECT_NE(PathErrorOf([&] { out.Add("--log", dir_ / "link"); }), "");
  EXPECT_NE(PathErrorOf([&] { out.Reserve("--clip", dir_ / "x", false); }), "");
  EXPECT_EQ(PathErrorOf([&] { out.Add("--log", dir_ / "y"); }), "");
}

TEST_F(OutputFilesTest, ALinkIsFollowedAndKept) {
  std::ofstream(dir_ / "real.json") << "old";
  fs::create_symlink(dir_ / "real.json", dir_ / "link.json");
  OutputFiles out;
  out.Add("--json", dir_ / "link.json");
  out.Begin();
  out.Stream("--json") << "new";
  out.Commit();
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.json"));
  EXPECT_EQ(Read(dir_ / "real.json"), "new");
}

TEST_F(OutputFilesTest, NewFilesGetTheUmasksModeAndReplacedOnesKeepTheirs) {
  const mode_t old_mask = ::umask(022);
  std::ofstream(dir_ / "old.json") << "x";
  fs::permissions(dir_ / "old.json", fs::perms(0640));
  OutputFiles out;
  out.Add("--json", dir_ / "new.json");
  out.Add("--log", dir_ / "old.json");
  out.Begin();
  out.Commit();
  ::umask(old_mask);
  EXPECT_EQ(fs::status(dir_ / "new.json").permissions(), fs::perms(0644));  // not mkstemp's 0600
  EXPECT_EQ(fs::status(dir_ / "old.json").permissions(), fs::perms(0640));
}

TEST_F(OutputFilesTest, AFolderRemovedBeforeBeginFailsThereLeavingNothing) {
  fs::create_directories(dir_ / "sub");
  OutputFiles out;
  out.Add("--json", dir_ / "a.json");
  out.Add("--log", dir_ / "sub" / "b.jsonl");
  fs::remove(dir_ / "sub");  // gone between the check and the start
  EXPECT_NE(PathErrorOf([&] { out.Begin(); }).find("--log"), std::string::npos);
  EXPECT_EQ(Listing(), (std::set<std::string>{}));  // a.json's temporary was removed too
}

TEST_F(OutputFilesTest, AFailedWriteRenamesNothing) {
  fs::create_directories(dir_ / "sub");
  OutputFiles out;
  out.Add("--json", dir_ / "a.json");
  out.Add("--log", dir_ / "sub" / "b.jsonl");
  out.Begin();
  out.Stream("--json") << "{}";
  out.Stream("--log").setstate(std::ios::badbit);  // as a full disk leaves it
  EXPECT_THROW(out.Commit(), OutputWriteError);
  EXPECT_EQ(Listing(), (std::set<std::string>{"sub"}));
  EXPECT_TRUE(fs::is_empty(dir_ / "sub"));
}

// --clip, --sheet: other code writes the temporary (as the MP4 encoder does: its own file
// beside it, renamed onto it); Commit renames it with the others.
TEST_F(OutputFilesTest, AFileWrittenElsewhereIsRenamedOnCommit) {
  std::ofstream(dir_ / "c.mp4") << "old clip";
  OutputFiles out;
  out.Add("--json", dir_ / "a.json");
  out.AddWrittenElsewhere("--clip", dir_ / "c.mp4");
  out.Begin();
  const fs::path temp = out.TemporaryOf("--clip");
  EXPECT_EQ(temp.parent_path(), fs::weakly_canonical(dir_));
  EXPECT_EQ(temp.filename().string().rfind(".c.mp4.tmp-", 0), 0U) << temp;
  EXPECT_TRUE(fs::is_regular_file(temp));  // created: the name is reserved
  EXPECT_THROW(out.Stream("--clip"), std::logic_error);
  std::ofstream(dir_ / "own.tmp") << "new clip";
  fs::rename(dir_ / "own.tmp", temp);
  out.Stream("--json") << "{}";
  EXPECT_EQ(Read(dir_ / "c.mp4"), "old clip");  // nothing before Commit
  out.Commit();
  EXPECT_EQ(Read(dir_ / "c.mp4"), "new clip");
  EXPECT_EQ(Read(dir_ / "a.json"), "{}");
  EXPECT_EQ(Listing(), (std::set<std::string>{"a.json", "c.mp4"}));
}

TEST_F(OutputFilesTest, AFileWrittenElsewhereIsRemovedWithoutCommit) {
  {
    OutputFiles out;
    out.AddWrittenElsewhere("--sheet", dir_ / "s.png");
    out.Begin();
    std::ofstream(out.TemporaryOf("--sheet")) << "png";
  }
  EXPECT_EQ(Listing(), (std::set<std::string>{}));
}

// the writer did not finish: the temporary is still Begin's empty file, or gone
TEST_F(OutputFilesTest, AFileNotWrittenElsewhereRenamesNothing) {
  for (const bool remove : {false, true}) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "c.mp4") << "old clip";
    OutputFiles out;
    out.Add("--json", dir_ / "a.json");
    out.AddWrittenElsewhere("--clip", dir_ / "c.mp4");
    out.AddWrittenElsewhere("--sheet", dir_ / "s.png");
    out.Begin();
    std::ofstream(out.TemporaryOf("--sheet")) << "png";
    out.Stream("--json") << "{}";
    if (remove) fs::remove(out.TemporaryOf("--clip"));
    try {
      out.Commit();
      ADD_FAILURE() << "Commit succeeded";
    } catch (const OutputWriteError& e) {
      EXPECT_NE(std::string(e.what()).find("--clip"), std::string::npos) << e.what();
    }
    EXPECT_EQ(Listing(), (std::set<std::string>{"c.mp4"})) << remove;
    EXPECT_EQ(Read(dir_ / "c.mp4"), "old clip");
  }
}

// `--json X.yaml` replaced the scenario it ran (issue 18): an output is never an input, by
// file identity (links and hard links followed), whichever is registered first
TEST_F(OutputFilesTest, AnOutputOnAnInputIsRefused) {
  std::ofstream(dir_ / "s.yaml") << "name: s\n";
  fs::create_symlink(dir_ / "s.yaml", dir_ / "link.yaml");
  fs::create_hard_link(dir_ / "s.yaml", dir_ / "hard.yaml");
  const std::string d = dir_.string();
  OutputFiles out;
  out.AddInput("the scenario", dir_ / "s.yaml");
  EXPECT_EQ(PathErrorOf([&] { out.Add("--json", dir_ / "s.yaml"); }),
            "--json " + d + "/s.yaml: is the scenario " + d +
                "/s.yaml (an output never replaces an input)");
  EXPECT_NE(PathErrorOf([&] { out.Add("--json", dir_ / "link.yaml"); }), "");
  EXPECT_NE(PathErrorOf([&] { out.Add("--log", dir_ / "hard.yaml"); }), "");
  OutputFiles later;
  later.Add("--json", dir_ / "link.yaml");
  EXPECT_NE(PathErrorOf([&] { later.AddInput("the car file", dir_ / "s.yaml"); }).find("--json"),
            std::string::npos);
  EXPECT_EQ(PathErrorOf([&] { later.AddInput("the scenario", dir_ / "missing.yaml"); }), "");
  EXPECT_EQ(Read(dir_ / "s.yaml"), "name: s\n");
}

// `sweep --json` inside `--media`, `--log` inside `--frames`, report's --out holding an input
TEST_F(OutputFilesTest, NoOutputLiesInsideAnotherOutputsFolder) {
  fs::create_directories(dir_ / "media");
  const std::string d = dir_.string();
  OutputFiles out;
  out.Reserve("--media", dir_ / "media", true);
  EXPECT_EQ(PathErrorOf([&] { out.Add("--json", dir_ / "media" / "all.json"); }),
            "--json " + d + "/media/all.json: inside the folder of --media " + d + "/media");
  OutputFiles run;
  run.Add("--log", dir_ / "media" / "log.jsonl");
  EXPECT_NE(PathErrorOf([&] { run.Reserve("--frames", dir_ / "media", true); }).find("holds"),
            std::string::npos);
  EXPECT_EQ(PathErrorOf([&] { run.Reserve("--frames", dir_ / "frames", true); }), "");
  std::ofstream(dir_ / "media" / "s.yaml") << "x";
  OutputFiles report;
  report.Container("--out", dir_ / "media");
  report.Add("--out (report.md)", dir_ / "media" / "report.md");  // its own outputs may
  EXPECT_EQ(PathErrorOf([&] { report.AddInput("the scenario", dir_ / "media" / "s.yaml"); }),
            "--out " + d + "/media: holds the scenario " + d +
                "/media/s.yaml (an output folder never holds an input)");
  EXPECT_TRUE(Listing() == (std::set<std::string>{"media"}));
}

// a later rename that fails puts back what the earlier ones replaced (issue 18): here the
// third target is replaced by a directory after Begin, so its rename cannot succeed
TEST_F(OutputFilesTest, AFailedRenameLeavesEveryTargetAsItWas) {
  std::ofstream(dir_ / "a.json") << "old a";
  std::ofstream(dir_ / "c.json") << "old c";
  OutputFiles out;
  out.Add("--json", dir_ / "a.json");
  out.Add("--log", dir_ / "b.jsonl");  // new: removed again
  out.Add("--sheet", dir_ / "c.json");
  out.Begin();
  out.Stream("--json") << "new a";
  out.Stream("--log") << "new b";
  out.Stream("--sheet") << "new c";
  fs::remove(dir_ / "c.json");
  fs::create_directories(dir_ / "c.json" / "full");  // a rename onto it fails
  try {
    out.Commit();
    ADD_FAILURE() << "committed";
  } catch (const OutputWriteError& e) {
    EXPECT_NE(std::string(e.what()).find("--sheet"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("every output is as it was"), std::string::npos);
  }
  EXPECT_EQ(Read(dir_ / "a.json"), "old a");
  EXPECT_FALSE(fs::exists(dir_ / "b.jsonl"));
  EXPECT_TRUE(fs::is_directory(dir_ / "c.json" / "full"));
  EXPECT_EQ(Listing(), (std::set<std::string>{"a.json", "c.json"}));  // no temporary, no backup
}

// a replaced target is kept until the end, then removed: nothing hidden stays beside it
TEST_F(OutputFilesTest, ACommitLeavesNoBackup) {
  std::ofstream(dir_ / "a.json") << "old a";
  OutputFiles out;
  out.Add("--json", dir_ / "a.json");
  out.Begin();
  out.Stream("--json") << "new a";
  out.Commit();
  EXPECT_EQ(Read(dir_ / "a.json"), "new a");
  EXPECT_EQ(Listing(), (std::set<std::string>{"a.json"}));
}

// report's plots/: filled in a staging folder under its own name, replacing the old one whole
TEST_F(OutputFilesTest, AStagedDirectoryReplacesTheOldOneOnCommit) {
  fs::create_directories(dir_ / "plots");
  std::ofstream(dir_ / "plots" / "old.png") << "old";
  OutputFiles out;
  out.AddDirectory("--out (plots/)", dir_ / "plots");
  out.Add("--json", dir_ / "runs.json");
  out.Begin();
  const fs::path staged = out.TemporaryOf("--out (plots/)");
  EXPECT_EQ(staged.filename(), "plots");
  EXPECT_TRUE(fs::is_directory(staged));
  std::ofstream(staged / "new.png") << "new";
  EXPECT_TRUE(fs::exists(dir_ / "plots" / "old.png"));  // nothing moves before Commit
  out.Commit();
  EXPECT_EQ(Read(dir_ / "plots" / "new.png"), "new");
  EXPECT_FALSE(fs::exists(dir_ / "plots" / "old.png"));
  EXPECT_EQ(Listing(), (std::set<std::string>{"plots", "runs.json"}));
}

TEST_F(OutputFilesTest, AStagedDirectoryWithoutCommitIsRemovedWithAllItHolds) {
  {
    OutputFiles out;
    out.AddDirectory("--out (plots/)", dir_ / "plots");
    out.Begin();
    std::ofstream(out.TemporaryOf("--out (plots/)") / "half.png") << "half";
  }
  EXPECT_EQ(Listing(), (std::set<std::string>{}));
}

}  // namespace
}  // namespace ddp::twin
