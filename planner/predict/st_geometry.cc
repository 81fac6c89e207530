#include "planner/predict/st_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace ddp::planner {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// widening of every projected half extent, so rounding never drops a touching placement
constexpr double kSlack = 1e-9;

// One straight piece of the ego path: reference point p + (s − c)·u for s in [s_min, s_max]
// (the first and last pieces extend to ∓∞: the path continues straight beyond its ends).
struct Piece {
  Eigen::Vector2d p;
  Eigen::Vector2d u;
  double c;
  double s_min;
  double s_max;
};

// The ego rectangle relative to its reference point, and its farthest corner's distance.
struct EgoShape {
  double half_length;
  double half_width;
  double offset;
  double reach;
};

// The inflated agent rectangle at one pose.
struct AgentBox {
  Eigen::Vector2d center;
  Eigen::Vector2d v;  // heading
  Eigen::Vector2d w;  // left of the heading
  double half_length;
  double half_width;
};

EgoShape MakeEgoShape(const Footprint& ego) {
  const double hl = 0.5 * ego.length, hw = 0.5 * ego.width;
  return {hl, hw, ego.center_offset, std::hypot(std::abs(ego.center_offset) + hl, hw)};
}

int PieceCount(const Path& path) { return static_cast<int>(path.points().size()) - 1; }

Piece MakePiece(const Path& path, int i) {
  const auto& pts = path.points();
  const int last = PieceCount(path) - 1;
  const double c0 = path.SegmentStart(i), c1 = path.SegmentStart(i + 1);
  return {pts[i], (pts[i + 1] - pts[i]) / (c1 - c0), c0, i == 0 ? -kInf : c0,
          i == last ? kInf : c1};
}

// Coordinate range of piece i, infinite along the directions in which it extends forever.
void PieceBox(const Path& path, int i, Eigen::Vector2d* lo, Eigen::Vector2d* hi) {
  const auto& pts = path.points();
  const int last = PieceCount(path) - 1;
  const Eigen::Vector2d& a = pts[i];
  const Eigen::Vector2d& b = pts[i + 1];
  *lo = a.cwiseMin(b);
  *hi = a.cwiseMax(b);
  for (int d = 0; d < 2; ++d) {
    const double dir = b[d] - a[d];
    if (i == last && dir > 0) (*hi)[d] = kInf;
    if (i == last && dir < 0) (*lo)[d] = -kInf;
    if (i == 0 && dir > 0) (*lo)[d] = -kInf;
    if (i == 0 && dir < 0) (*hi)[d] = kInf;
  }
}

// |alpha + beta·σ| ≤ r as an interval of σ intersected into [lo, hi]; false when empty.
bool Narrow(double alpha, double beta, double r, double* lo, double* hi) {
  if (beta == 0.0) return std::abs(alpha) <= r;
  double a = (-r - alpha) / beta, b = (r - alpha) / beta;
  if (a > b) std::swap(a, b);
  *lo = std::max(*lo, a);
  *hi = std::min(*hi, b);
  return *lo <= *hi;
}

// Exact arc-length interval on one piece where the two rectangles overlap or touch: the
// separating-axis test on the axes u, n (ego) and v, w (agent), each linear in s because the
// ego only translates along u on a straight piece. False when the interval is empty.
bool PieceInterval(const Piece& piece, const EgoShape& e, const AgentBox& a, double* s_lo,
                   double* s_hi) {
  const Eigen::Vector2d n(-piece.u.y(), piece.u.x());
  // ego centre − agent centre = d0 + σ·u with σ = s − c + offset
  const Eigen::Vector2d d0 = piece.p - a.center;
  const double uv = piece.u.dot(a.v), uw = piece.u.dot(a.w);
  const double nv = n.dot(a.v), nw = n.dot(a.w);
  const double ru = e.half_length + a.half_length * std::abs(uv) + a.half_width * std::abs(uw);
  const double rn = e.half_width + a.half_length * std::abs(nv) + a.half_width * std::abs(nw);
  const double rv = a.half_length + e.half_length * std::abs(uv) + e.half_width * std::abs(nv);
  const double rw = a.half_width + e.half_length * std::abs(uw) + e.half_width * std::abs(nw);
  double lo = -kInf, hi = kInf;
  if (!Narrow(d0.dot(n), 0.0, rn + kSlack, &lo, &hi)) return false;
  if (!Narrow(d0.dot(piece.u), 1.0, ru + kSlack, &lo, &hi)) return false;
  if (!Narrow(d0.dot(a.v), uv, rv + kSlack, &lo, &hi)) return false;
  if (!Narrow(d0.dot(a.w), uw, rw + kSlack, &lo, &hi)) return false;
  const double shift = piece.c - e.offset;  // s = σ + c − offset
  *s_lo = std::max(lo + shift, piece.s_min);
  *s_hi = std::min(hi + shift, piece.s_max);
  return *s_lo <= *s_hi;
}

// Per-pose work shared by BlockedInterval, SweptInterval and ObstaclesFromTrajectory over a
// set of pieces.
class PoseTester {
 public:
  PoseTester(const Footprint& ego, const Footprint& agent, double margin)
      : ego_(MakeEgoShape(ego)),
        agent_half_length_(0.5 * agent.length + margin),
        agent_half_width_(0.5 * agent.width + margin),
        agent_offset_(agent.center_offset),
        reach_(ego_.reach + std::hypot(agent_half_length_, agent_half_width_) +
               std::abs(agent_offset_) + 4 * kSlack) {}

  // Largest distance between the ego's reference point and the agent's pose at any contact.
  double reach() const { return reach_; }

  // The inflated agent rectangle at one pose.
  AgentBox BoxAt(const Pose2& pose, double widen = 0.0) const {
    AgentBox box;
    box.v = Eigen::Vector2d(std::cos(pose.heading), std::sin(pose.heading));
    box.w = Eigen::Vector2d(-box.v.y(), box.v.x());
    box.center = Eigen::Vector2d(pose.x, pose.y) + agent_offset_ * box.v;
    box.half_length = agent_half_length_;
    box.half_width = agent_half_width_ + widen;
    return box;
  }

  // A rectangle that holds the inflated agent at every instant between its rectangles a and b
  // at two consecutive samples, when between them its route turns one way by the heading
  // change θ (< 150°) and its heading stays between theirs: the centre stays within
  // (c/2)·tan(θ/2) of the chord c between the two centres (the apex of the triangle the
  // tangents at both ends make with the chord; plus |offset|·tan(θ/2) for a centre ahead of
  // the pose), and turning by at most θ/2 from the middle heading widens the rectangle by its
  // other half extent times tan(θ/2) ≥ sin(θ/2) (cos ≤ 1).
  AgentBox SweptBox(const AgentBox& a, const AgentBox& b) const {
    // the middle heading is the bisector of the two; t = tan(θ/2) = sin θ / (1 + cos θ), which
    // also bounds the half turn θ/2 itself (x ≤ tan x), so no trigonometry per step
    const double cos_t = a.v.dot(b.v);
    const double sin_t = std::abs(a.v.x() * b.v.y() - a.v.y() * b.v.x());
    const double t =
        cos_t > -kMaxTurnCos ? std::min(sin_t / (1 + cos_t), kMaxHalfTurnTan) : kMaxHalfTurnTan;
    AgentBox box;
    const Eigen::Vector2d bis = a.v + b.v;
    box.v = bis.norm() > 1e-9 ? Eigen::Vector2d(bis.normalized()) : a.w;
    box.w = Eigen::Vector2d(-box.v.y(), box.v.x());
    box.center = 0.5 * (a.center + b.center);
    const Eigen::Vector2d d = b.center - a.center;
    const double dev = 0.5 * d.norm() * t + std::abs(agent_offset_) * t;
    // the half extents of the rectangles it joins (a band's may be widened, BoxAt)
    const double hl = std::max(a.half_length, b.half_length);
    const double hw = std::max(a.half_width, b.half_width);
    box.half_length = hl + hw * t + 0.5 * std::abs(d.dot(box.v)) + dev;
    box.half_width = hw + hl * t + 0.5 * std::abs(d.dot(box.w)) + dev;
    return box;
  }

  // Largest distance between the ego's reference point and `box`'s centre at any contact.
  double ReachOf(const AgentBox& box) const {
    return ego_.reach + std::hypot(box.half_length, box.half_width) + 4 * kSlack;
  }

  std::optional<SInterval> Blocked(const std::vector<Piece>& pieces, const Pose2& pose) const {
    return Blocked(pieces, BoxAt(pose));
  }

  std::optional<SInterval> Blocked(const std::vector<Piece>& pieces, const AgentBox& box) const {
    const Eigen::Vector2d& q = box.center;
    const double reach = ReachOf(box);
    double lo = kInf, hi = -kInf;
    for (const Piece& piece : pieces) {
      // bounding-circle rejection: closest reference point of the piece to the box's centre
      const double s = std::clamp(piece.c + (q - piece.p).dot(piece.u), piece.s_min, piece.s_max);
      if ((piece.p + (s - piece.c) * piece.u - q).squaredNorm() > reach * reach) continue;
      double a, b;
      if (PieceInterval(piece, ego_, box, &a, &b)) {
        lo = std::min(lo, a);  // hull of the pieces' intervals
        hi = std::max(hi, b);
      }
    }
    if (lo > hi) return std::nullopt;
    return SInterval{lo, hi};
  }

 private:
  // beyond a turn of 150° between two samples the chord bound is capped (see SweptBox):
  // tan 75° and cos 150° = −cos 30°
  static constexpr double kMaxHalfTurnTan = 3.7320508075688772;
  static constexpr double kMaxTurnCos = 0.86602540378443865;

  EgoShape ego_;
  double agent_half_length_;
  double agent_half_width_;
  double agent_offset_;
  double reach_;
};

std::optional<SInterval> Hull(const std::optional<SInterval>& a,
                              const std::optional<SInterval>& b) {
  if (!a) return b;
  if (!b) return a;
  return SInterval{std::min(a->lo, b->lo), std::max(a->hi, b->hi)};
}

// Sample j of `count` holds the hull of the steps on either side of it (swept[j − 1] and
// swept[j]; one sample: swept[0]), so the band, linear between samples, holds the agent at
// every instant of both (FORMATS.md §1 semantics); consecutive blocked samples form one
// obstacle.
template <typename TimeOf>
void AppendObstacles(const std::vector<std::optional<SInterval>>& swept, TimeOf time_of,
                     size_t count, const std::string& agent_name, std::vector<StObstacle>* out) {
  bool open = false;  // the last sample was blocked: extend its obstacle
  for (size_t j = 0; j < count; ++j) {
    const std::optional<SInterval> blocked =
        count == 1 ? swept[0]
                   : Hull(j > 0 ? swept[j - 1] : std::nullopt,
                          j + 1 < count ? swept[j] : std::nullopt);
    if (!blocked) {
      open = false;
      continue;
    }
    if (!open) {
      out->push_back(StObstacle{agent_name, {}});
      open = true;
    }
    out->back().samples.push_back({time_of(j), blocked->lo, blocked->hi});
  }
}

std::vector<Piece> AllPieces(const Path& path) {
  std::vector<Piece> pieces;
  pieces.reserve(PieceCount(path));
  for (int i = 0; i < PieceCount(path); ++i) pieces.push_back(MakePiece(path, i));
  return pieces;
}

void RequireFootprint(const Footprint& f, const std::string& name) {
  if (!(std::isfinite(f.length) && f.length > 0)) {
    throw std::invalid_argument(name + ".length must be positive and finite");
  }
  if (!(std::isfinite(f.width) && f.width > 0)) {
    throw std::invalid_argument(name + ".width must be positive and finite");
  }
  if (!std::isfinite(f.center_offset)) {
    throw std::invalid_argument(name + ".center_offset is not finite");
  }
}

void RequireCommon(const Footprint& ego, const Footprint& agent, double margin) {
  RequireFootprint(ego, "ego");
  RequireFootprint(agent, "agent_footprint");
  if (!(std::isfinite(margin) && margin >= 0)) {
    throw std::invalid_argument("margin must be non-negative and finite");
  }
}

bool PoseFinite(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.heading);
}

}  // namespace

std::optional<SInterval> BlockedInterval(const Path& ego_path, const Footprint& ego,
                                         const Pose2& agent, const Footprint& agent_footprint,
                                         double margin) {
  RequireCommon(ego, agent_footprint, margin);
  if (!PoseFinite(agent)) throw std::invalid_argument("agent pose is not finite");
  const PoseTester tester(ego, agent_footprint, margin);
  return tester.Blocked(AllPieces(ego_path), agent);
}

std::optional<SInterval> SweptInterval(const Path& ego_path, const Footprint& ego, const Pose2& a,
                                       const Pose2& b, const Footprint& agent_footprint,
                                       double margin) {
  RequireCommon(ego, agent_footprint, margin);
  if (!PoseFinite(a) || !PoseFinite(b)) throw std::invalid_argument("agent pose is not finite");
  const PoseTester tester(ego, agent_footprint, margin);
  return tester.Blocked(AllPieces(ego_path), tester.SweptBox(tester.BoxAt(a), tester.BoxAt(b)));
}

std::vector<StObstacle> ObstaclesFromTrajectory(const Path& ego_path, const Footprint& ego,
                                                const std::vector<TimedPose>& agent,
                                                const Footprint& agent_footprint, double margin,
                                                const std::string& agent_name) {
  RequireCommon(ego, agent_footprint, margin);
  for (size_t j = 0; j < agent.size(); ++j) {
    const TimedPose& tp = agent[j];
    const auto fail = [j](const char* what) {
      throw std::invalid_argument("agent[" + std::to_string(j) + "]" + what);
    };
    if (!std::isfinite(tp.t)) fail(".t is not finite");
    if (j > 0 && !(tp.t > agent[j - 1].t)) fail(".t is not after the previous sample");
    if (!PoseFinite(tp.pose)) fail(".pose is not finite");
  }
  std::vector<StObstacle> out;
  if (agent.empty()) return out;

  // the rectangle that holds the agent over each step between samples; with one sample, the
  // instant itself
  const PoseTester tester(ego, agent_footprint, margin);
  std::vector<AgentBox> at;
  at.reserve(agent.size());
  for (const TimedPose& tp : agent) at.push_back(tester.BoxAt(tp.pose));
  std::vector<AgentBox> boxes;
  if (agent.size() == 1) boxes.push_back(at[0]);
  for (size_t j = 0; j + 1 < agent.size(); ++j) boxes.push_back(tester.SweptBox(at[j], at[j + 1]));

  // keep only the pieces of the path that come within reach of some box, then, per run of
  // kChunk boxes, those within reach of that run
  auto extent = [&](size_t from, size_t to, Eigen::Vector2d* lo, Eigen::Vector2d* hi) {
    *lo = Eigen::Vector2d::Constant(kInf);
    *hi = Eigen::Vector2d::Constant(-kInf);
    double reach = 0.0;
    for (size_t j = from; j < to; ++j) {
      *lo = lo->cwiseMin(boxes[j].center);
      *hi = hi->cwiseMax(boxes[j].center);
      reach = std::max(reach, tester.ReachOf(boxes[j]));
    }
    return reach;
  };
  struct Near {
    Piece piece;
    Eigen::Vector2d lo, hi;
  };
  std::vector<Near> near;
  {
    Eigen::Vector2d lo, hi;
    const double reach = extent(0, boxes.size(), &lo, &hi);
    for (int i = 0; i < PieceCount(ego_path); ++i) {
      Eigen::Vector2d plo, phi;
      PieceBox(ego_path, i, &plo, &phi);
      if ((plo.array() <= hi.array() + reach).all() && (phi.array() >= lo.array() - reach).all()) {
        near.push_back({MakePiece(ego_path, i), plo, phi});
      }
    }
  }
  if (near.empty()) return out;
  constexpr size_t kChunk = 8;
  std::vector<std::optional<SInterval>> swept(boxes.size());
  std::vector<Piece> pieces;
  pieces.reserve(near.size());
  for (size_t start = 0; start < boxes.size(); start += kChunk) {
    const size_t end = std::min(boxes.size(), start + kChunk);
    Eigen::Vector2d lo, hi;
    const double reach = extent(start, end, &lo, &hi);
    pieces.clear();
    for (const Near& c : near) {
      if ((c.lo.array() <= hi.array() + reach).all() &&
          (c.hi.array() >= lo.array() - reach).all()) {
        pieces.push_back(c.piece);
      }
    }
    if (pieces.empty()) continue;
    for (size_t j = start; j < end; ++j) swept[j] = tester.Blocked(pieces, boxes[j]);
  }

  AppendObstacles(swept, [&](size_t j) { return agent[j].t; }, agent.size(), agent_name, &out);
  return out;
}

std::vector<StObstacle> ObstaclesFromBand(const Path& ego_path, const Footprint& ego,
                                          const RouteBand& band, const Footprint& agent_footprint,
                                          double margin, const std::string& agent_name) {
  RequireCommon(ego, agent_footprint, margin);
  const std::vector<RouteBandSample>& samples = band.samples;
  for (size_t j = 0; j < samples.size(); ++j) {
    const RouteBandSample& b = samples[j];
    const auto fail = [j](const char* what) {
      throw std::invalid_argument("band[" + std::to_string(j) + "]" + what);
    };
    if (!std::isfinite(b.t)) fail(".t is not finite");
    if (j > 0 && !(b.t > samples[j - 1].t)) fail(".t is not after the previous sample");
    if (!(std::isfinite(b.s_lo) && std::isfinite(b.s_hi) && b.s_lo <= b.s_hi)) {
      fail(": s_lo and s_hi must be finite, s_lo <= s_hi");
    }
    if (!(std::isfinite(b.lateral) && b.lateral >= 0.0)) fail(".lateral must be >= 0 and finite");
  }
  std::vector<StObstacle> out;
  if (samples.empty()) return out;
  const PoseTester tester(ego, agent_footprint, margin);
  const std::vector<Piece> pieces = AllPieces(ego_path);
  const Path& route = band.route;
  const auto pose_at = [&](double s) {
    const Point2 p = route.PointAt(s);
    return Pose2{p.x(), p.y(), route.HeadingAt(s)};
  };
  // Step j (samples j and j + 1; one sample: itself) covers every arc the band reaches in it:
  // both bounds only grow or hold, and are linear enough between samples that the hull of the
  // two samples' intervals holds them (the rate bounds are monotone in time). Each straight
  // leg of the route inside it is one SweptBox, exact on a leg; a vertex turns the box.
  const size_t steps = samples.size() == 1 ? 1 : samples.size() - 1;
  std::vector<std::optional<SInterval>> swept(steps);
  for (size_t j = 0; j < steps; ++j) {
    const RouteBandSample& a = samples[j];
    const RouteBandSample& b = samples[std::min(j + 1, samples.size() - 1)];
    const double lo = std::clamp(std::min(a.s_lo, b.s_lo), 0.0, route.length());
    const double hi = std::clamp(std::max(a.s_hi, b.s_hi), 0.0, route.length());
    const double widen = std::max(a.lateral, b.lateral);
    std::optional<SInterval> hull;
    double from = lo;
    for (int i = route.SegmentAt(lo) + 1; i <= PieceCount(route) && from <= hi; ++i) {
      const double to = std::min(hi, route.SegmentStart(i));
      const AgentBox box =
          to > from ? tester.SweptBox(tester.BoxAt(pose_at(from), widen),
                                      tester.BoxAt(pose_at(to), widen))
                    : tester.BoxAt(pose_at(from), widen);
      hull = Hull(hull, tester.Blocked(pieces, box));
      if (to >= hi) break;
      from = to;
    }
    swept[j] = hull;
  }
  AppendObstacles(swept, [&](size_t j) { return samples[j].t; }, samples.size(), agent_name, &out);
  return out;
}

std::vector<TimedPose> SampleTrajectory(const AgentMotion& m, double t_now, double dt, int steps) {
  if (!(std::isfinite(dt) && dt > 0)) throw std::invalid_argument("dt must be positive");
  if (steps < 0) throw std::invalid_argument("steps must be non-negative");
  if (!std::isfinite(t_now)) throw std::invalid_argument("t_now is not finite");
  std::vector<TimedPose> out;
  out.reserve(steps + 1);
  for (int k = 0; k <= steps; ++k) out.push_back({k * dt, m.PoseAt(t_now + k * dt)});
  return out;
}

}  // namespace ddp::planner
