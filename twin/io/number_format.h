#pragma once

/// @file
/// How the twin prints a number in text meant for people (summaries, tables, report.md,
/// messages) and in the XML and plots it writes: the one definition of each format, so
/// the same value prints the same everywhere.

#include <string>

namespace ddp::twin {

/// v with `decimals` digits after the point (printf's %.Nf). A value that rounds to zero
/// prints without a sign: "0.00", never "-0.00" (a car at rest settles at −2e-6 m/s).
std::string FormatFixed(double v, int decimals = 2);

/// v with at most `significant` significant digits and no trailing zeros, in exponent form
/// when very large or small (printf's %.Ng); 6 is what a std::ostream prints by default.
std::string FormatGeneral(double v, int significant = 6);

}  // namespace ddp::twin
