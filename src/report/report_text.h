#pragma once
// Number formatting shared by the report's tables: "-" for NaN, percentages, Wilson intervals,
// CSV numbers, file-name slugs.

#include <string>

#include "eval/wilson.h"

namespace mtac::report {

// printf-style formatting of one number; "-" for NaN.
std::string Format(const char* format, double value);
// "42%" for 0.42.
std::string Percent(double fraction);
// "[31%, 55%]"; "-" when the interval is NaN (no trials).
std::string IntervalText(const eval::Interval& interval);
// %.6g, empty for NaN.
std::string CsvNumber(double value);
// The test-map courses of a cell: "held-out" (NaN scale, mixed difficulties) or "band 50%".
std::string BandLabel(double scale);
// A name usable in file names (letters, digits and '-' kept, the rest '_').
std::string Slug(const std::string& text);

}  // namespace mtac::report
