#include "twin/report/report_plots.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "planner/core/planning_problem.h"
#include "twin/io/safe_name.h"
#include "twin/render/subprocess.h"
#include "twin/scenario/truth_text.h"

namespace ddp::twin {

namespace fs = std::filesystem;

namespace {

// one colour per planner, in planner::kAllPlanners' order
constexpr std::array<const char*, planner::kAllPlanners.size()> kPlannerColours = {
    "#1f77b4", "#d62728", "#2ca02c"};
constexpr std::array<const char*, 6> kFutureColours = {"#ff7f0e", "#9467bd", "#8c564b",
                                                       "#e377c2", "#17becf", "#bcbd22"};

// gnuplot with `args`, its output discarded; its exit status, -1 when it cannot be started
int Gnuplot(const std::vector<std::string>& args, const render::SpawnOptions& options = {}) {
  std::vector<std::string> argv = {"gnuplot"};
  argv.insert(argv.end(), args.begin(), args.end());
  try {
    return render::RunProgram(argv, options);
  } catch (const render::SpawnError&) {
    return -1;
  }
}

void WriteFile(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error(p.string() + ": cannot write");
}

void RunGnuplot(const fs::path& relative) {
  const fs::path script = fs::absolute(relative);
  const fs::path log = script.string() + ".log";
  // the script names its data and output relative to its own folder; "./" keeps a name
  // starting with '-' from being read as an option
  render::SpawnOptions in_folder;
  in_folder.working_dir = script.parent_path();
  in_folder.stderr_file = log;
  if (Gnuplot({"./" + script.filename().string()}, in_folder) != 0) {
    std::ifstream in(log);
    std::string line;
    std::getline(in, line);
    throw std::runtime_error("gnuplot " + script.string() + ": " + line);
  }
  fs::remove(log);
}

// The plot command of the series in `plots`, then the data, the script and the PNG beside
// them; the PNG's file name.
std::string FinishPlot(const fs::path& dir, const std::string& stem, const std::string& data,
                       std::string script, const std::vector<std::string>& plots) {
  script += "plot ";
  for (size_t i = 0; i < plots.size(); ++i) script += (i ? ", \\\n     " : "") + plots[i];
  script += "\n";
  WriteFile(PathInside(dir, stem + ".dat"), data);
  WriteFile(PathInside(dir, stem + ".gp"), script);
  RunGnuplot(PathInside(dir, stem + ".gp"));
  return stem + ".png";
}

std::string Header(const std::string& terminal, const std::string& png, const std::string& title) {
  std::ostringstream s;
  s << "set terminal " << terminal << " size 800,450"
    << (terminal == "pngcairo" ? " font 'sans,10'" : "")
    << "\nset termoption noenhanced\nset output " << GnuplotString(png) << "\nset title "
    << GnuplotString(title) << "\nset grid\nset key inside right bottom box opaque\n";
  return s.str();
}

// The data file of a plot, as the script names it.
std::string DataFile(const std::string& stem) { return GnuplotString(stem + ".dat"); }

// The parts of the joint futures' names ("a=x,b=y") that differ between them: a label
// without the agents every future agrees on (a parked car, certain walkers).
std::vector<std::string> ShortLabels(const std::vector<std::string>& names) {
  std::vector<std::vector<std::string>> parts;
  for (const std::string& n : names) {
    std::vector<std::string> p;
    std::stringstream in(n);
    std::string item;
    while (std::getline(in, item, ',')) p.push_back(item);
    parts.push_back(p);
  }
  std::vector<std::string> labels;
  for (size_t i = 0; i < names.size(); ++i) {
    std::string label;
    for (size_t k = 0; k < parts[i].size(); ++k) {
      bool common = true;
      for (const auto& other : parts) {
        common = common && other.size() == parts[i].size() && other[k] == parts[i][k];
      }
      if (!common) label += (label.empty() ? "" : ",") + parts[i][k];
    }
    labels.push_back(label.empty() ? names[i] : label);
  }
  return labels;
}

// A title that fits the picture: the truth is left out when it is long (the report's
// heading names it).
std::string Title(const std::string& scenario, const std::string& truth, const std::string& what) {
  const std::string full = scenario + ", truth " + truth + ": " + what;
  return full.size() <= 90 ? full : scenario + ": " + what;
}

struct Group {
  std::string scenario, truth;
  std::map<std::string, const CaseResult*> by_planner;
};

// Speed over time, the three planners; the reveal (multi's) as a dashed line.
std::string SpeedPlot(const fs::path& dir, const std::string& stem, const Group& g,
                      const std::string& terminal) {
  std::ostringstream data, gp;
  gp << Header(terminal, stem + ".png", Title(g.scenario, g.truth, "true speed (seed 0)"))
     << "set xlabel 't (s)'\nset ylabel 'speed (m/s)'\nset yrange [0:*]\n"
     << "set key inside left bottom box opaque\n";
  const auto multi = g.by_planner.find(planner::ToString(planner::PlannerKind::kMulti));
  if (multi != g.by_planner.end() && multi->second->run.reveal_s) {
    const double r = *multi->second->run.reveal_s;
    gp << "set arrow from " << r << ", graph 0 to " << r
       << ", graph 1 nohead dashtype 2 lc rgb '#555555'\nset label 'reveal' at " << r
       << ", graph 0.05 right offset -0.5,0 front\n";
  }
  std::vector<std::string> plots;
  int block = 0;
  for (size_t i = 0; i < planner::kAllPlanners.size(); ++i) {
    const char* name = planner::ToString(planner::kAllPlanners[i]);
    const auto it = g.by_planner.find(name);
    if (it == g.by_planner.end()) continue;
    data << "# " << name << ": t (s), true speed (m/s)\n";
    for (const auto& [t, v] : it->second->speed) data << t << " " << v << "\n";
    data << "\n\n";
    plots.push_back(DataFile(stem) + " index " + std::to_string(block++) +
                    " using 1:2 with lines lw 2 lc rgb '" + kPlannerColours[i] + "' title " +
                    GnuplotString(name));
  }
  return FinishPlot(dir, stem, data.str(), gp.str(), plots);
}

// The ST graph of multi's last plan before the reveal.
std::string StPlot(const fs::path& dir, const std::string& stem, const Group& g,
                   const StSnapshot& st, const std::string& terminal) {
  std::ostringstream data, gp;
  const double td = st.decision_step * st.dt;
  char when[96];
  std::snprintf(when, sizeof when, "multi's last plan before the reveal (%.1f s)", st.t);
  gp << Header(terminal, stem + ".png", Title(g.scenario, g.truth, when))
     << "set xlabel 't from the plan (s)'\nset ylabel 's along the ego path (m)'\n"
     << "set style fill transparent solid 0.3 noborder\n"
     << "set arrow from " << td << ", graph 0 to " << td
     << ", graph 1 nohead dashtype 2 lc rgb '#555555'\nset label 't_d' at " << td
     << ", graph 0.95 offset 0.5,0\n";
  std::vector<std::string> names;
  for (const StSnapshot::FutureBands& f : st.futures) names.push_back(f.name);
  const std::vector<std::string> labels = ShortLabels(names);
  std::vector<std::string> plots;
  int block = 0;
  for (size_t f = 0; f < st.futures.size(); ++f) {
    const char* colour = kFutureColours[f % kFutureColours.size()];
    bool titled = false;
    for (const auto& samples : st.futures[f].obstacles) {
      data << "# future " << st.futures[f].name << ": t, s_lo, s_hi\n";
      for (const planner::BandSample& b : samples) data << b.t << " " << b.s_lo << " " << b.s_hi << "\n";
      data << "\n\n";
      char prob[32];
      std::snprintf(prob, sizeof prob, " (p %.2f)", st.futures[f].probability);
      plots.push_back(
          DataFile(stem) + " index " + std::to_string(block++) +
          " using 1:2:3 with filledcurves lc rgb '" + colour + "' " +
          (titled ? "notitle" : "title " + GnuplotString("obstacles: " + labels[f] + prob)));
      titled = true;
    }
  }
  for (const StSnapshot::Branch& b : st.branches) {
    size_t f = 0;
    while (f < st.futures.size() && st.futures[f].name != b.future) ++f;
    const char* colour = kFutureColours[f % kFutureColours.size()];
    data << "# branch " << b.future << ": t, s\n";
    for (size_t k = 0; k < b.s.size(); ++k) data << k * st.dt << " " << b.s[k] << "\n";
    data << "\n\n";
    plots.push_back(DataFile(stem) + " index " + std::to_string(block++) +
                    " using 1:2 with lines lw 2 lc rgb '" + colour + "' title " +
                    GnuplotString("branch: " + (f < labels.size() ? labels[f] : b.future)));
  }
  // the trunk over the branches: steps 0..d, shared by all
  if (!st.branches.empty()) {
    data << "# trunk: t, s\n";
    const std::vector<double>& s = st.branches.front().s;
    for (int k = 0; k <= st.decision_step && k < static_cast<int>(s.size()); ++k) {
      data << k * st.dt << " " << s[k] << "\n";
    }
    data << "\n\n";
    plots.push_back(DataFile(stem) + " index " + std::to_string(block++) +
                    " using 1:2 with lines lw 4 lc rgb '#1f77b4' title 'trunk (to t_d)'");
  }
  return FinishPlot(dir, stem, data.str(), gp.str(), plots);
}

}  // namespace

std::string GnuplotString(std::string_view text) {
  std::string quoted = "'";
  for (const char c : text) {
    // a line break would end the command: the rest of the line would be gnuplot's to run
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      throw std::invalid_argument("a gnuplot string cannot hold control characters: " +
                                  std::string(text));
    }
    quoted += c == '\'' ? std::string("''") : std::string(1, c);
  }
  return quoted + "'";
}

std::string TruthSlug(const std::string& truth) {
  std::string s;
  for (char c : truth) {
    if (c == '=') {
      s += '-';
    } else if (c == ',') {
      s += '_';
    } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') {
      s += c;
    } else {
      s += '.';
    }
  }
  return s;
}

std::string FindGnuplotTerminal() {
  if (Gnuplot({"--version"}) != 0) {
    throw GnuplotUnavailable("gnuplot not found on PATH (Debian: apt-get install gnuplot-nox)");
  }
  for (const char* t : {"pngcairo", "png"}) {
    if (Gnuplot({"-e", std::string("set terminal ") + t}) == 0) return t;
  }
  throw GnuplotUnavailable("gnuplot has neither the pngcairo nor the png terminal");
}

std::vector<PlotFiles> WritePlots(const fs::path& dir, const std::vector<CaseResult>& results,
                                  const std::string& terminal) {
  std::vector<Group> groups;
  for (const CaseResult& r : results) {
    if (r.speed.empty()) continue;
    const std::string truth = TruthText(r.run.metrics.truth);
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
      return g.scenario == r.run.metrics.scenario && g.truth == truth;
    });
    if (it == groups.end())
      it = groups.insert(groups.end(), Group{r.run.metrics.scenario, truth, {}});
    it->by_planner[r.run.metrics.planner] = &r;
  }
  const fs::path plots = dir / "plots";
  fs::create_directories(plots);
  std::vector<PlotFiles> files;
  for (const Group& g : groups) {
    const std::string stem = g.scenario + "__" + TruthSlug(g.truth);
    PlotFiles f{g.scenario, g.truth, "plots/" + SpeedPlot(plots, stem + "__speed", g, terminal), {}};
    const auto multi = g.by_planner.find(planner::ToString(planner::PlannerKind::kMulti));
    if (multi != g.by_planner.end() && multi->second->st) {
      f.st_png = "plots/" + StPlot(plots, stem + "__st", g, *multi->second->st, terminal);
    }
    files.push_back(f);
  }
  return files;
}

}  // namespace ddp::twin
