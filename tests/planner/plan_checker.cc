#include "tests/planner/plan_checker.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <utility>

namespace ddp::planner::testing {

namespace {

using nlohmann::json;

struct W {
  double v_ref = 3.0, w_v = 1.0, w_a = 1.0, w_j = 0.1, w_s = 0.1;
};

W Weights(const json& problem) {
  W w;
  if (!problem.contains("weights")) return w;
  const json& j = problem["weights"];
  w.v_ref = j.value("v_ref", w.v_ref);
  w.w_v = j.value("w_v", w.w_v);
  w.w_a = j.value("w_a", w.w_a);
  w.w_j = j.value("w_j", w.w_j);
  w.w_s = j.value("w_s", w.w_s);
  return w;
}

// Blocked interval of an obstacle at time t, straight from the JSON definition.
std::optional<std::pair<double, double>> Blocked(const json& o, double t) {
  constexpr double eps = 1e-9;
  if (o.contains("samples")) {
    const json& s = o["samples"];
    const double tf = s.front()[0].get<double>(), tl = s.back()[0].get<double>();
    if (t < tf - eps || t > tl + eps) return std::nullopt;
    if (s.size() == 1 || t <= tf)
      return std::make_pair(s.front()[1].get<double>(), s.front()[2].get<double>());
    for (size_t i = 0; i + 1 < s.size(); ++i) {
      const double ta = s[i][0], tb = s[i + 1][0];
      if (t >= ta && t <= tb) {
        const double u = (t - ta) / (tb - ta);
        const double lo =
            s[i][1].get<double>() + u * (s[i + 1][1].get<double>() - s[i][1].get<double>());
        const double hi =
            s[i][2].get<double>() + u * (s[i + 1][2].get<double>() - s[i][2].get<double>());
        return std::make_pair(lo, hi);
      }
    }
    return std::make_pair(s.back()[1].get<double>(), s.back()[2].get<double>());
  }
  const double t0 = o["t0"], t1 = o["t1"];
  if (t < t0 - eps || t > t1 + eps) return std::nullopt;
  return std::make_pair(o["s_lo"].get<double>(), o["s_hi"].get<double>());
}

double BranchCost(const json& b, const W& w) {
  const size_t n = b["j"].size();
  double c = 0.0;
  for (size_t k = 1; k <= n; ++k) {
    const double v = b["v"][k], a = b["a"][k];
    c += w.w_v * (v - w.v_ref) * (v - w.v_ref) + w.w_a * a * a;
  }
  for (size_t k = 0; k < n; ++k) {
    const double j = b["j"][k];
    c += w.w_j * j * j;
  }
  return c - w.w_s * b["s"][n].get<double>();
}

// Every number of a JSON document finite (NaN and infinity are no plan).
bool AllFinite(const json& j) {
  if (j.is_number_float()) return std::isfinite(j.get<double>());
  if (j.is_array() || j.is_object()) {
    for (const json& e : j) {
      if (!AllFinite(e)) return false;
    }
  }
  return true;
}

// The obstacle's times inside [a, b]: the window's ends and every band sample (or rectangle
// end) between them (the band is linear between samples, so its extremes over the part of
// the window it spans are among these).
std::vector<double> WindowTimes(const json& o, double a, double b) {
  std::vector<double> t{a, b};
  if (o.contains("samples")) {
    for (const json& smp : o["samples"]) {
      const double ts = smp[0];
      if (ts > a && ts < b) t.push_back(ts);
    }
  } else {
    // a rectangle's span may begin or end inside the window
    for (const char* key : {"t0", "t1"}) {
      const double ts = o[key];
      if (ts > a && ts < b) t.push_back(ts);
    }
  }
  return t;
}

// Whether a branch may meet an obstacle, in continuous time (README "Obstacles in continuous
// time"): "after" holds when s_k ≤ s_lo(t) at every t of (t_{k−1}, t_k], "before" when
// s_k ≥ s_hi(t) at every t of [t_k, t_{k+1}) (the instants t_0 and t_N at the horizon's ends),
// each with the README's sub-step rollback δ = j_max·dt³/12 and a margin of tol (a branch
// within tol of a side is not clearly clear of the obstacle). The band is continuous, so its
// extreme over a half-open window is its value at the open end where the span goes on there.
bool Meets(const json& o, const json& b, int n, double dt, double j_max, double tol) {
  const double margin = std::max(j_max, 0.0) * dt * dt * dt / 12 + tol;
  bool before = true, after = true;
  for (int k = 0; k <= n; ++k) {
    const double s = b["s"][k];
    const double ya = k == 0 ? 0.0 : (k - 1) * dt, pb = k == n ? n * dt : (k + 1) * dt;
    for (double t : WindowTimes(o, ya, k * dt)) {
      // (t_{k−1}, t_k]: the open end counts by continuity where the span goes on past it
      if (k > 0 && t == ya && !Blocked(o, ya + 1e-6)) continue;
      if (const auto iv = Blocked(o, t)) after = after && s <= iv->first - margin;
    }
    for (double t : WindowTimes(o, k * dt, pb)) {
      // [t_k, t_{k+1}): likewise where the span reaches the open end from before it
      if (k < n && t == pb && !Blocked(o, pb - 1e-6)) continue;
      if (const auto iv = Blocked(o, t)) before = before && s >= iv->second + margin;
    }
  }
  return !before && !after;
}

}  // namespace

double RecomputeCost(const json& problem, const json& plan) {
  const W w = Weights(problem);
  double c = 0.0;
  for (const json& b : plan["branches"]) c += b["probability"].get<double>() * BranchCost(b, w);
  return c;
}

std::vector<std::string> CheckPlan(const json& problem, const json& plan, const CheckOptions& opt) {
  std::vector<std::string> errors;
  auto fail = [&errors](const std::string& what) { errors.push_back(what); };
  if (!AllFinite(plan)) {
    fail("a number in the plan is NaN or infinite");
    return errors;
  }
  const int n = problem["steps"];
  const double dt = problem["dt"];
  const json& lim = problem["limits"];
  const double v_max = lim["v_max"], a_min = lim["a_min"], a_max = lim["a_max"];
  const double j_min = lim["j_min"], j_max = lim["j_max"];
  const double tol = opt.tol;
  if (plan["steps"] != n) fail("steps differ");
  const std::string status = plan["status"];
  const bool rest_wait =
      plan.contains("stats") && plan["stats"].value("rest_wait", false) && status == "ok";
  if (status != "ok" && status != "fallback" && status != "emergency") {
    fail("unknown status " + status);
    return errors;
  }
  const int d = plan["decision_step"];
  if (d < 0 || d > n) fail("decision_step out of range");
  const json& branches = plan["branches"];
  const std::string kind = plan["planner"];
  const size_t m = problem["futures"].size();
  if (kind == "most_likely" ? branches.size() != 1 : branches.size() != m) {
    fail("wrong number of branches");
    return errors;
  }
  if (kind != "multi" && d != n) fail("baselines must report d = N");
  if (status != "ok" && d != n) fail(status + " plans must report d = N");
  // a fallback starts at step 1 of a planned branch of the previous plan (README rule 7: the
  // revealed future's own branch first, then the others by probability, the first that still
  // avoids the current obstacles): the one whose shift the plan's first branch is, else the
  // most probable (whose mismatch is then reported below)
  const json* shifted_from = nullptr;
  if (status == "fallback") {
    if (opt.previous == nullptr) {
      fail("a fallback plan, but no previous plan to check it against");
      return errors;
    }
    double best = -1.0;
    const json& first = branches.empty() ? plan : branches[0];
    auto is_shift_of = [&](const json& prev) {
      if (!first.contains("s") || prev["s"].size() != first["s"].size()) return false;
      for (int k = 0; k < n; ++k) {
        if (std::abs(first["s"][k].get<double>() - prev["s"][k + 1].get<double>()) > tol ||
            std::abs(first["v"][k].get<double>() - prev["v"][k + 1].get<double>()) > tol) {
          return false;
        }
      }
      return true;
    };
    for (const json& b : (*opt.previous)["branches"]) {
      if (b.value("dropped", false)) continue;
      if (is_shift_of(b)) {
        shifted_from = &b;
        break;
      }
      if (b["probability"].get<double>() > best) {
        best = b["probability"];
        shifted_from = &b;
      }
    }
    if (shifted_from == nullptr || (*shifted_from)["j"].size() != size_t(n)) {
      fail("the previous plan has no branch of this horizon to shift");
      return errors;
    }
  }
  for (size_t bi = 0; bi < branches.size(); ++bi) {
    const json& b = branches[bi];
    std::ostringstream id;
    id << "branch " << bi << " (" << b["future"].get<std::string>() << ")";
    const size_t points = static_cast<size_t>(n) + 1;
    if (b["s"].size() != points || b["v"].size() != points || b["a"].size() != points ||
        b["j"].size() != static_cast<size_t>(n)) {
      fail(id.str() + ": wrong vector sizes");
      continue;
    }
    auto S = [&](int k) { return b["s"][k].get<double>(); };
    auto V = [&](int k) { return b["v"][k].get<double>(); };
    auto A = [&](int k) { return b["a"][k].get<double>(); };
    auto J = [&](int k) { return b["j"][k].get<double>(); };
    const json& ego = problem["ego"];
    if (status != "fallback" && (std::abs(S(0) - ego["s"].get<double>()) > tol ||
                                 std::abs(V(0) - ego["v"].get<double>()) > tol ||
                                 std::abs(A(0) - ego["a"].get<double>()) > tol)) {
      fail(id.str() + ": does not start at the ego state");
    }
    if (status == "fallback") {
      const json& p = *shifted_from;
      for (int k = 0; k < n; ++k) {
        if (std::abs(S(k) - p["s"][k + 1].get<double>()) > tol ||
            std::abs(V(k) - p["v"][k + 1].get<double>()) > tol ||
            std::abs(A(k) - p["a"][k + 1].get<double>()) > tol ||
            (k + 1 < n && std::abs(J(k) - p["j"][k + 1].get<double>()) > tol)) {
          fail(id.str() + ": not the previous plan shifted one step, at step " +
               std::to_string(k));
          break;
        }
      }
    }
    // dynamics, with the status's one allowed exception
    // emergency, and a rest wait (an ok plan holding the car still: README "How a plan is
    // chosen", rule 7): the step where the car comes to rest
    int rest_step = -1;
    for (int k = 0; k < n && opt.check_dynamics; ++k) {
      const double s1 = S(k) + V(k) * dt + A(k) * dt * dt / 2 + J(k) * dt * dt * dt / 6;
      const double v1 = V(k) + A(k) * dt + J(k) * dt * dt / 2;
      const double a1 = A(k) + J(k) * dt;
      if (std::abs(S(k + 1) - s1) <= tol && std::abs(V(k + 1) - v1) <= tol &&
          std::abs(A(k + 1) - a1) <= tol) {
        continue;
      }
      if ((status == "emergency" || rest_wait) && rest_step < 0 && std::abs(V(k + 1)) <= tol &&
          std::abs(A(k + 1)) <= tol && S(k + 1) >= S(k) - tol &&
          S(k + 1) <= S(k) + V(k) * dt + tol) {
        rest_step = k;
        continue;
      }
      // the appended step of a fallback (or one it inherited) clamps the speed at 0
      if (status == "fallback" && v1 < 0 && std::abs(V(k + 1)) <= tol &&
          std::abs(S(k + 1) - s1) <= tol && std::abs(A(k + 1) - a1) <= tol) {
        continue;
      }
      fail(id.str() + ": dynamics broken at step " + std::to_string(k));
      break;
    }
    if (rest_step >= 0) {
      for (int k = rest_step + 1; k <= n; ++k) {
        if (std::abs(V(k)) > tol || std::abs(A(k)) > tol || std::abs(S(k) - S(rest_step + 1)) > tol) {
          fail(id.str() + ": leaves rest at step " + std::to_string(k));
          break;
        }
      }
    }
    for (int k = 0; k < n && opt.check_limits; ++k) {
      if (J(k) < j_min - tol || J(k) > j_max + tol) {
        fail(id.str() + ": j limit at " + std::to_string(k));
        break;
      }
    }
    for (int k = 1; k <= n && opt.check_limits; ++k) {
      if (V(k) < -tol) {
        fail(id.str() + ": reverses at " + std::to_string(k));
        break;
      }
      if (status == "emergency") {
        // outside [a_min, a_max] at the start: never further out; never above max(a_0, 0)
        const double out_prev = std::max({A(k - 1) - a_max, a_min - A(k - 1), 0.0});
        const double out = std::max({A(k) - a_max, a_min - A(k), 0.0});
        if (out > out_prev + tol || A(k) > std::max(A(0), 0.0) + tol) {
          fail(id.str() + ": emergency acceleration moves away from its limits at " +
               std::to_string(k));
          break;
        }
        if (A(k - 1) <= 0 && A(k) <= 0 && V(k) > V(k - 1) + tol) {
          fail(id.str() + ": emergency speeds up while braking at " + std::to_string(k));
          break;
        }
        continue;
      }
      if (status == "fallback" && k == n) {
        // the appended step takes a toward 0, but never ends above v_max (or the speed it
        // started from, when already above it): there it brakes, at j_min if need be (a
        // previous plan that ended at v_max still accelerating can overshoot a little)
        const double v_cap = std::max(v_max, V(k - 1));
        const bool hardest = std::abs(J(k - 1) - j_min) <= tol;
        const bool capped = hardest || std::abs(V(k) - v_cap) <= tol;
        if ((V(k) > v_cap + tol && !hardest) ||
            (std::abs(A(k)) > std::abs(A(k - 1)) + tol && !capped)) {
          fail(id.str() + ": the appended fallback step leaves the limits");
        }
        continue;
      }
      if (V(k) > v_max + tol) {
        fail(id.str() + ": v limit at " + std::to_string(k));
        break;
      }
      if (A(k) < a_min - tol || A(k) > a_max + tol) {
        fail(id.str() + ": a limit at " + std::to_string(k));
        break;
      }
    }
    // the declared side of every obstacle of the branch's future
    size_t fi = bi;
    if (kind == "most_likely") {
      for (size_t i = 0; i < m; ++i) {
        if (problem["futures"][i]["name"] == b["future"]) fi = i;
      }
    }
    const json& fut = problem["futures"][fi];
    const json obstacles = fut.value("obstacles", json::array());
    if (b["decisions"].size() != obstacles.size()) {
      fail(id.str() + ": one decision per obstacle expected");
      continue;
    }
    // not planned to a side: the sides are classified after the fact, `none` allowed
    const bool after_the_fact = status != "ok" || rest_wait || b.value("dropped", false);
    for (size_t oi = 0; oi < obstacles.size(); ++oi) {
      const std::string side = b["decisions"][oi];
      if (side == "none") {
        if (!after_the_fact) {
          fail(id.str() + ": obstacle " + std::to_string(oi) + " has no side in a planned branch");
        } else if (!Meets(obstacles[oi], b, n, dt, j_max, tol)) {
          fail(id.str() + ": obstacle " + std::to_string(oi) +
               " is classified `none` but the branch keeps clear of it");
        }
        continue;
      }
      for (int k = 0; k <= n; ++k) {
        const auto iv = Blocked(obstacles[oi], k * dt);
        if (!iv) continue;
        const bool ok = side == "before"  ? S(k) >= iv->second - tol
                        : side == "after" ? S(k) <= iv->first + tol
                                          : false;
        if (!ok) {
          fail(id.str() + ": obstacle " + std::to_string(oi) + " (" + side + ") violated at step " +
               std::to_string(k));
          break;
        }
      }
    }
    // the trunk: identical s, v, a over 0..d and j over 0..d-1
    const json& r = branches[0];
    for (int k = 0; k <= d; ++k) {
      if (std::abs(S(k) - r["s"][k].get<double>()) > tol ||
          std::abs(V(k) - r["v"][k].get<double>()) > tol ||
          std::abs(A(k) - r["a"][k].get<double>()) > tol ||
          (k < d && std::abs(J(k) - r["j"][k].get<double>()) > tol)) {
        fail(id.str() + ": trunk differs at step " + std::to_string(k));
        break;
      }
    }
  }
  const double cost = RecomputeCost(problem, plan);
  const double reported = plan["cost"];
  if (std::abs(cost - reported) > 1e-6 * std::max(1.0, std::abs(cost))) {
    fail("cost " + std::to_string(reported) + " differs from recomputed " + std::to_string(cost));
  }
  double psum = 0.0;
  for (const json& b : branches) psum += b["probability"].get<double>();
  if (std::abs(psum - 1.0) > 1e-9) fail("branch probabilities do not sum to 1");
  return errors;
}

}  // namespace ddp::planner::testing
