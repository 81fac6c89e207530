#pragma once

/// @file
/// The documented size limits of a planning problem (README "Limits"), checked where input
/// enters: `plan` checks the bytes and the nesting depth before it builds a JSON document, and
/// ValidateProblem (problem_validation.h) the counts, for `plan`, the twin and the library
/// alike. Each is generous for real use — about ten times what the shipped problems and
/// scenarios need — and together they bound the planner's time and memory (the measured worst
/// case is in the README).

#include <cstddef>

namespace ddp::planner {

/// Bytes of one problem file. The twin's largest problem (4 joint futures of five_agents.yaml,
/// a few bands of N + 1 samples each) is about 30 kB at N = 50 and 0.6 MB at N = 1000.
inline constexpr std::size_t kMaxProblemBytes = std::size_t{8} << 20;  // 8 MiB

/// Nesting depth of the JSON document (brackets outside strings, the document's own counted):
/// the format needs 7 (document, futures, future, obstacles, obstacle, samples, sample).
inline constexpr int kMaxJsonDepth = 64;

/// Steps N of the horizon (FORMATS.md §1: 1..1000).
inline constexpr int kMaxSteps = 1000;

/// Joint futures m of one problem. The shipped scenarios need at most 4 (five_agents.yaml);
/// the twin caps its joint futures to this (twin side of issue #12).
inline constexpr int kMaxFutures = 64;

/// Futures × steps: the size of the multi-future QP (one branch of N steps per future), whose
/// solves dominate the worst case. 64 futures at N = 250, or 16 at N = 1000; the shipped
/// scenarios need 4 × 50.
inline constexpr int kMaxFutureSteps = 16000;

/// Obstacles of one future. A shipped future has at most a handful (one band per agent and
/// crossing of the path); `conservative` merges every kept future's obstacles into one.
inline constexpr int kMaxObstaclesPerFuture = 1000;

/// Obstacles in all futures together: bounds `conservative`'s merged future and the memory of
/// sampling every obstacle at every step (obstacles × (N + 1) intervals).
inline constexpr int kMaxObstaclesTotal = 10000;

/// Samples of one band obstacle. The twin gives one per step (N + 1 ≤ 1001).
inline constexpr int kMaxSamplesPerBand = 2000;

}  // namespace ddp::planner
