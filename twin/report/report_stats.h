#pragma once

/// @file
/// The report's statistics: a mean with its 95 % confidence interval (Student t, two-sided,
/// over independent samples — for paired differences, the samples are the differences) and
/// a rate with its 95 % Wilson score interval (right for counts near 0 or n, where the
/// normal approximation gives nonsense such as [0, 0] for 0 of 10).

#include <cstddef>
#include <vector>

namespace ddp::twin {

/// A mean and its 95 % interval; n < 2 leaves the interval at the mean (no spread known).
struct MeanEstimate {
  size_t n = 0;
  double mean = 0.0;
  double lo = 0.0;
  double hi = 0.0;
};

/// count of n, with the 95 % Wilson score interval (n = 0: rate 0, interval [0, 1]).
struct RateEstimate {
  size_t count = 0;
  size_t n = 0;
  double rate = 0.0;
  double lo = 0.0;
  double hi = 1.0;
};

/// The 0.975 quantile of Student's t with df ≥ 1 degrees of freedom (table to 30, then the
/// Cornish–Fisher expansion, within 1e-4 of the exact value).
double StudentT975(size_t df);

/// Mean ± t_{0.975, n−1} · s / √n.
MeanEstimate MeanWithCi(const std::vector<double>& samples);

/// The Wilson score interval at z = 1.96.
RateEstimate RateWithCi(size_t count, size_t n);

}  // namespace ddp::twin
