#include "twin/report/report_stats.h"

#include <array>
#include <cmath>
#include <stdexcept>

namespace ddp::twin {

namespace {
constexpr double kZ975 = 1.959963984540054;
}  // namespace

double StudentT975(size_t df) {
  static constexpr std::array<double, 30> kTable = {
      12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060, 2.2622, 2.2281,
      2.2010,  2.1788, 2.1604, 2.1448, 2.1314, 2.1199, 2.1098, 2.1009, 2.0930, 2.0860,
      2.0796,  2.0739, 2.0687, 2.0639, 2.0595, 2.0555, 2.0518, 2.0484, 2.0452, 2.0423};
  if (df == 0) throw std::invalid_argument("Student t needs at least one degree of freedom");
  if (df <= kTable.size()) return kTable[df - 1];
  // Cornish–Fisher expansion of the t quantile in 1/ν around the normal quantile
  const double z = kZ975, nu = static_cast<double>(df);
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  return z + (z3 + z) / (4 * nu) + (5 * z5 + 16 * z3 + 3 * z) / (96 * nu * nu) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * nu * nu * nu);
}

MeanEstimate MeanWithCi(const std::vector<double>& x) {
  MeanEstimate e;
  e.n = x.size();
  if (x.empty()) return e;
  double sum = 0.0;
  for (double v : x) sum += v;
  e.mean = sum / static_cast<double>(x.size());
  e.lo = e.hi = e.mean;
  if (x.size() < 2) return e;
  double ss = 0.0;
  for (double v : x) ss += (v - e.mean) * (v - e.mean);
  const double sd = std::sqrt(ss / static_cast<double>(x.size() - 1));
  const double half = StudentT975(x.size() - 1) * sd / std::sqrt(static_cast<double>(x.size()));
  e.lo = e.mean - half;
  e.hi = e.mean + half;
  return e;
}

RateEstimate RateWithCi(size_t count, size_t n) {
  if (count > n) throw std::invalid_argument("a rate's count exceeds its total");
  RateEstimate r;
  r.count = count;
  r.n = n;
  if (n == 0) return r;
  const double nn = static_cast<double>(n), p = static_cast<double>(count) / nn;
  const double z2 = kZ975 * kZ975;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = kZ975 / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  r.rate = p;
  r.lo = count == 0 ? 0.0 : centre - half;
  r.hi = count == n ? 1.0 : centre + half;
  return r;
}

}  // namespace ddp::twin
