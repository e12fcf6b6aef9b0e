#pragma once
// What every number on a command line must be, in one place: finite, and not
// so large that the float32 the GPU computes in has no precision left (beyond
// 2^24 a float32 holds no fraction; --phi 1e40 is not an angle). parseCommandLine
// gives every floating-point option of every tool this check; range validators
// below print their bounds as numbers one can read (CLI11's own print the largest
// double in full).
#include <CLI/CLI.hpp>

namespace ibl {

// The magnitude above which a floating-point option is refused unless marked wide.
inline constexpr double kLargestOptionValue = 16777216.0;  // 2^24

// "--x: 0 is below the minimum 1" / "above the maximum". Integer and real options alike.
CLI::Validator atLeast(double minimum);
CLI::Validator between(double minimum, double maximum);
CLI::Validator positive();  // "--x: 0 is not positive"

// Marks a floating-point option that may hold any finite value (thresholds of squared errors).
CLI::Option* wideNumber(CLI::Option* option);

// Adds the finite-value check to every floating-point option of app and its subcommands.
void checkEveryNumber(CLI::App& app);

}  // namespace ibl
