// The report's plots (twin/report/report_plots.h): the .dat and .gp files written for a
// hand-made set of traced runs. gnuplot is a fake on PATH (a script that exits 0, or 1 with a
// message), so the test pins our files, needs no gnuplot, and sees how a failing one is told.
// Then with the real gnuplot: names and paths are data, never code (a name with quotes, an
// --out with quotes draw their plots and run nothing; a name that is code or a path exits 2).

#include "twin/report/report_plots.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/skip_or_fail.h"
#include "tests/temp_dir_test.h"
#include "tests/test_paths.h"
#include "tests/twin/crossing_scenario.h"
#include "twin/render/subprocess.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

CaseResult Traced(const char* planner, std::vector<std::pair<double, double>> speed) {
  CaseResult r;
  r.run.metrics.scenario = "ped";
  r.run.metrics.planner = planner;
  r.run.metrics.truth = {{"car", "parked"}, {"ped", "crosses"}};
  r.speed = std::move(speed);
  return r;
}

// multi with a reveal at 4.3 s and its last plan before it; the other two without.
std::vector<CaseResult> Results() {
  CaseResult multi = Traced("multi", {{0.0, 2.0}, {0.02, 1.5}});
  multi.run.reveal_s = 4.3;
  StSnapshot st;
  st.t = 4.2;
  st.dt = 0.5;
  st.decision_step = 1;
  st.futures = {{"car=parked,ped=crosses", 0.2, {{{0.0, 3.0, 4.0}, {0.5, 3.5, 4.5}}}},
                {"car=parked,ped=walks_on", 0.8, {}}};
  st.branches = {{"car=parked,ped=crosses", {0.0, 1.0, 1.5}},
                 {"car=parked,ped=walks_on", {0.0, 1.0, 2.0}}};
  multi.st = st;
  return {Traced("conservative", {{0.0, 2.0}, {0.02, 1.25}}), multi,
          Traced("most_likely", {{0.0, 2.0}}), CaseResult{}};  // the last untraced
}

// a fresh folder per test
class PlotsDirTest : public test::TempDirTest {
 protected:
  PlotsDirTest() : TempDirTest("twin_plots") {}
};

class ReportPlotsTest : public PlotsDirTest {
 protected:
  void SetUp() override {
    PlotsDirTest::SetUp();
    fs::create_directories(dir_ / "bin");
    const char* path = std::getenv("PATH");
    old_path_ = path ? path : "";
    ::setenv("PATH", (dir_ / "bin").c_str(), 1);  // only the fake gnuplot
  }
  void TearDown() override {
    ::setenv("PATH", old_path_.c_str(), 1);
    PlotsDirTest::TearDown();
  }
  // a gnuplot that runs `body` (sh)
  void FakeGnuplot(const std::string& body) {
    const fs::path g = dir_ / "bin" / "gnuplot";
    std::ofstream(g) << "#!/bin/sh\n" << body << "\n";
    fs::permissions(g, fs::perms::owner_all);
  }
  std::string old_path_;
};

TEST_F(ReportPlotsTest, SpeedPlotDataAndScript) {
  FakeGnuplot("exit 0");
  const std::vector<CaseResult> results = Results();
  const std::vector<PlotFiles> plots = WritePlots(dir_, results, "pngcairo");
  ASSERT_EQ(plots.size(), 1U);  // one scenario and truth
  EXPECT_EQ(plots[0].scenario, "ped");
  EXPECT_EQ(plots[0].truth, "car=parked,ped=crosses");
  const std::string stem = "ped__car-parked_ped-crosses";
  EXPECT_EQ(plots[0].speed_png, "plots/" + stem + "__speed.png");
  ASSERT_TRUE(plots[0].st_png);
  EXPECT_EQ(*plots[0].st_png, "plots/" + stem + "__st.png");
  // the planners in kAllPlanners' order, whatever order the runs came in
  EXPECT_EQ(Read(dir_ / "plots" / (stem + "__speed.dat")),
            "# multi: t (s), true speed (m/s)\n0 2\n0.02 1.5\n\n\n"
            "# most_likely: t (s), true speed (m/s)\n0 2\n\n\n"
            "# conservative: t (s), true speed (m/s)\n0 2\n0.02 1.25\n\n\n");
  const std::string gp = Read(dir_ / "plots" / (stem + "__speed.gp"));
  EXPECT_EQ(gp.rfind("set terminal pngcairo size 800,450 font 'sans,10'\n", 0), 0U);
  EXPECT_TRUE(Has(gp, "set output '" + stem + "__speed.png'\n"));
  EXPECT_TRUE(Has(gp, "set title 'ped, truth car=parked,ped=crosses: true speed (seed 0)'\n"));
  EXPECT_TRUE(Has(gp, "set arrow from 4.3, graph 0 to 4.3, graph 1 nohead"));
  EXPECT_TRUE(Has(gp, "plot '" + stem +
                          "__speed.dat' index 0 using 1:2 with lines lw 2 lc rgb "
                          "'#1f77b4' title 'multi', \\\n     '" +
                          stem +
                          "__speed.dat' index 1 using 1:2 with lines lw 2 lc rgb '#d62728' title "
                          "'most_likely', \\\n     '" +
                          stem +
                          "__speed.dat' index 2 using 1:2 with lines lw 2 lc rgb '#2ca02c' title "
                          "'conservative'\n"));
}

TEST_F(ReportPlotsTest, StPlotBandsBranchesAndTrunk) {
  FakeGnuplot("exit 0");
  const std::vector<CaseResult> results = Results();
  WritePlots(dir_, results, "png");
  const std::string stem = "ped__car-parked_ped-crosses__st";
  EXPECT_EQ(Read(dir_ / "plots" / (stem + ".dat")),
            "# future car=parked,ped=crosses: t, s_lo, s_hi\n0 3 4\n0.5 3.5 4.5\n\n\n"
            "# branch car=parked,ped=crosses: t, s\n0 0\n0.5 1\n1 1.5\n\n\n"
            "# branch car=parked,ped=walks_on: t, s\n0 0\n0.5 1\n1 2\n\n\n"
            "# trunk: t, s\n0 0\n0.5 1\n\n\n");
  const std::string gp = Read(dir_ / "plots" / (stem + ".gp"));
  EXPECT_EQ(gp.rfind("set terminal png size 800,450\n", 0), 0U);  // libgd: no font option
  EXPECT_TRUE(Has(gp,
                  "set title 'ped, truth car=parked,ped=crosses: multi''s last plan before "
                  "the reveal (4.2 s)'\n"));
  EXPECT_TRUE(Has(gp, "set arrow from 0.5, graph 0 to 0.5, graph 1"));  // t_d = 1 × 0.5 s
  // labels without the agent every future agrees on (the parked car)
  EXPECT_TRUE(Has(gp,
                  "index 0 using 1:2:3 with filledcurves lc rgb '#ff7f0e' title "
                  "'obstacles: ped=crosses (p 0.20)'"));
  EXPECT_TRUE(Has(gp,
                  "index 1 using 1:2 with lines lw 2 lc rgb '#ff7f0e' title 'branch: "
                  "ped=crosses'"));
  EXPECT_TRUE(Has(gp,
                  "index 2 using 1:2 with lines lw 2 lc rgb '#9467bd' title 'branch: "
                  "ped=walks_on'"));
  EXPECT_TRUE(Has(gp,
                  "index 3 using 1:2 with lines lw 4 lc rgb '#1f77b4' title 'trunk (to "
                  "t_d)'\n"));
}

TEST_F(ReportPlotsTest, NoStPlotWithoutMultisPlanAndNoPlotsWithoutTraces) {
  FakeGnuplot("exit 0");
  std::vector<CaseResult> results = Results();
  results[1].st.reset();
  const std::vector<PlotFiles> plots = WritePlots(dir_, results, "png");
  ASSERT_EQ(plots.size(), 1U);
  EXPECT_FALSE(plots[0].st_png);
  EXPECT_FALSE(fs::exists(dir_ / "plots" / "ped__car-parked_ped-crosses__st.gp"));
  EXPECT_TRUE(WritePlots(dir_, {CaseResult{}}, "png").empty());
}

TEST_F(ReportPlotsTest, AFailingGnuplotIsNamedWithItsFirstLine) {
  FakeGnuplot("echo 'line 3: unknown terminal' >&2\necho more >&2\nexit 1");
  const std::vector<CaseResult> results = Results();
  try {
    WritePlots(dir_, results, "png");
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Has(e.what(), "__speed.gp: line 3: unknown terminal")) << e.what();
    EXPECT_FALSE(Has(e.what(), "more")) << e.what();
  }
}

TEST_F(ReportPlotsTest, TerminalIsPngcairoElsePngElseUnavailable) {
  FakeGnuplot("exit 0");
  EXPECT_EQ(FindGnuplotTerminal(), "pngcairo");
  FakeGnuplot("case \"$2\" in *pngcairo*) exit 1;; esac\nexit 0");
  EXPECT_EQ(FindGnuplotTerminal(), "png");
  FakeGnuplot("case \"$1\" in --version) exit 0;; esac\nexit 1");
  EXPECT_THROW(FindGnuplotTerminal(), GnuplotUnavailable);
  fs::remove(dir_ / "bin" / "gnuplot");
  EXPECT_THROW(FindGnuplotTerminal(), GnuplotUnavailable);
}

TEST(ReportPlots, TruthSlugIsAFileNamePart) {
  EXPECT_EQ(TruthSlug("ped=crosses,car=turns"), "ped-crosses_car-turns");
  EXPECT_EQ(TruthSlug("a b/c"), "a.b.c");
  EXPECT_EQ(TruthSlug("-"), "-");
}

TEST(ReportPlots, GnuplotStringsAreSingleQuotedWithQuotesDoubled) {
  EXPECT_EQ(GnuplotString("multi"), "'multi'");
  EXPECT_EQ(GnuplotString("it's"), "'it''s'");
  // gnuplot runs `...` and expands @... inside double quotes only
  EXPECT_EQ(GnuplotString("a \"b\" `c` @d \\e"), "'a \"b\" `c` @d \\e'");
  EXPECT_EQ(GnuplotString(""), "''");
  EXPECT_THROW(GnuplotString("a\nset output '/x'"), std::invalid_argument);
  EXPECT_THROW(GnuplotString("a\rb"), std::invalid_argument);
}

// every series of a traced run named `scenario`
std::vector<CaseResult> ResultsNamed(const std::string& scenario) {
  std::vector<CaseResult> results = Results();
  for (CaseResult& r : results) r.run.metrics.scenario = scenario;
  return results;
}

TEST_F(ReportPlotsTest, ANameWithQuotesIsQuotedInTheScript) {
  FakeGnuplot("exit 0");
  WritePlots(dir_, ResultsNamed("it's"), "png");
  const std::string gp = Read(dir_ / "plots" / "it's__car-parked_ped-crosses__speed.gp");
  EXPECT_TRUE(Has(gp, "set output 'it''s__car-parked_ped-crosses__speed.png'\n"));
  EXPECT_TRUE(Has(gp, "set title 'it''s, truth car=parked,ped=crosses: true speed (seed 0)'\n"));
  EXPECT_TRUE(Has(gp, "plot 'it''s__car-parked_ped-crosses__speed.dat' index 0 "));
}

bool Found(const fs::path& dir, const std::string& name) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().filename() == name) return true;
  }
  return false;
}

// the names directly in dir, sorted
std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST_F(ReportPlotsTest, ANameThatWouldLeaveThePlotsFolderIsRefused) {
  FakeGnuplot("exit 0");
  fs::create_directories(dir_ / "out");
  EXPECT_THROW(WritePlots(dir_ / "out", ResultsNamed("../../ESCAPED"), "png"),
               std::invalid_argument);
  EXPECT_EQ(Entries(dir_), (std::vector<std::string>{"bin", "out"}));
  EXPECT_EQ(Entries(dir_ / "out"), (std::vector<std::string>{"plots"}));
  EXPECT_TRUE(fs::is_empty(dir_ / "out" / "plots"));
}

// With the gnuplot on PATH (Debian gnuplot-nox; scripts/install-deps.sh installs it).
class ReportPlotsGnuplotTest : public PlotsDirTest {
 protected:
  void SetUp() override {
    PlotsDirTest::SetUp();
    try {
      terminal_ = FindGnuplotTerminal();
    } catch (const GnuplotUnavailable& e) {
      DDPLAN_SKIP_OR_FAIL() << e.what();
    }
  }
  // `twin args` run in dir_ without a shell, its stderr in dir_/err.txt: the exit status
  int Twin(std::vector<std::string> args) const {
    args.insert(args.begin(), (ddp::test::BinDir() / "twin").string());
    render::SpawnOptions o;
    o.working_dir = dir_;
    o.stderr_file = dir_ / "err.txt";
    return render::RunProgram(args, o);
  }
  std::string terminal_;
};

const std::vector<std::string> kReportOfOneRun = {"--seeds", "1",    "--jobs",    "1",
                                                  "--noise", "none", "--shift",   "none",
                                                  "--speed", "none", "--latency", "none"};

TEST_F(ReportPlotsGnuplotTest, ANameWithQuotesIsDrawnAndRunsNothing) {
  const std::string name = "it's `touch X` \"@x\"; system('touch X')";
  const std::vector<PlotFiles> plots = WritePlots(dir_, ResultsNamed(name), terminal_);
  ASSERT_EQ(plots.size(), 1U);
  EXPECT_GT(fs::file_size(dir_ / plots[0].speed_png), 0U);
  ASSERT_TRUE(plots[0].st_png);
  EXPECT_GT(fs::file_size(dir_ / *plots[0].st_png), 0U);
  EXPECT_FALSE(Found(dir_, "X"));
}

TEST_F(ReportPlotsGnuplotTest, AnOutWithQuotesGetsItsPlotsAndRunsNothing) {
  std::ofstream(dir_ / "s.yaml") << testing::CrossingScenarioYaml("quoted_out", "1.0", "crosses");
  const fs::path out = dir_ / "out';touch X;'\"`touch X`\"";
  std::vector<std::string> args = {"report", "s.yaml", "--out", out.string()};
  args.insert(args.end(), kReportOfOneRun.begin(), kReportOfOneRun.end());
  ASSERT_EQ(Twin(args), 0) << Read(dir_ / "err.txt");
  EXPECT_TRUE(fs::exists(out / "report.md"));
  for (const char* truth : {"ped-walks_on", "ped-crosses"}) {
    const fs::path png = out / "plots" / ("quoted_out__" + std::string(truth) + "__speed.png");
    EXPECT_TRUE(fs::exists(png)) << png;
  }
  EXPECT_FALSE(Found(dir_, "X"));
}

// issue #18: what a shell, gnuplot or a path would read as code or a folder is refused before
// anything runs or is written
TEST_F(ReportPlotsGnuplotTest, ANameThatIsCodeOrAPathExits2NamingItAndCreatesNothing) {
  const std::string shell = "\"a';touch X;'b\"";
  const std::string gnuplot = "'g\"; x=system(\"touch X\"); y=\"'";
  struct Bad {
    std::string from, to, field;
  };
  const std::vector<Bad> bad = {
      {"name: NAME\n", "name: " + shell + "\n", "name"},
      {"name: NAME\n", "name: " + gnuplot + "\n", "name"},
      {"name: NAME\n", "name: ../../ESCAPED\n", "name"},
      {"  - name: ped\n", "  - name: " + shell + "\n", "agents[0].name"},
      {"      - name: crosses\n", "      - name: " + gnuplot + "\n", "agents[0].futures[1].name"}};
  fs::create_directories(dir_ / "out");
  for (const Bad& b : bad) {
    std::string yaml = testing::CrossingScenarioYaml("NAME", "1.0", "crosses");
    const size_t at = yaml.find(b.from);
    ASSERT_NE(at, std::string::npos) << b.from;
    std::ofstream(dir_ / "s.yaml") << yaml.replace(at, b.from.size(), b.to);
    std::vector<std::string> args = {"report", "s.yaml", "--out", "out"};
    args.insert(args.end(), kReportOfOneRun.begin(), kReportOfOneRun.end());
    EXPECT_EQ(Twin(args), 2) << b.to;
    const std::string err = Read(dir_ / "err.txt");
    EXPECT_TRUE(Has(err, "s.yaml: " + b.field + ": must be 1 to 64 characters")) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_EQ(Entries(dir_), (std::vector<std::string>{"err.txt", "out", "s.yaml"})) << b.to;
    EXPECT_TRUE(fs::is_empty(dir_ / "out")) << b.to;
  }
}

}  // namespace
}  // namespace ddp::twin
