#include "report/report_text.h"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace mtac::report {

std::string Format(const char* format, double value) {
  if (std::isnan(value)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

std::string Percent(double fraction) { return Format("%.0f%%", 100.0 * fraction); }

std::string IntervalText(const eval::Interval& i) {
  if (std::isnan(i.lower)) return "-";
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict, its bug 105329) on the chained
  // operator+ of a literal and temporaries.
  std::string text = "[";
  text += Percent(i.lower);
  text += ", ";
  text += Percent(i.upper);
  text += "]";
  return text;
}

std::string CsvNumber(double value) { return std::isnan(value) ? "" : Format("%.6g", value); }

std::string BandLabel(double scale) {
  return std::isnan(scale) ? "held-out" : "band " + Percent(scale);
}

std::string Slug(const std::string& text) {
  std::string out;
  for (char c : text) out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_';
  return out.empty() ? "_" : out;
}

}  // namespace mtac::report
