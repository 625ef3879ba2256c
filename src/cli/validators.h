#pragma once
// Checks for numeric command-line options beyond CLI11's own: CLI11's ranges let NaN through
// (every comparison with NaN is false), so numbers are also checked to be finite.

#include <CLI/CLI.hpp>

namespace mtac::cli {

// A finite number (not NaN, not an infinity).
CLI::Validator FiniteNumber();

}  // namespace mtac::cli
