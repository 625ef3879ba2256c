#include "core/config_check.h"

#include <cctype>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mtac::config {
namespace {

// Whole numbers in full ("10000000", not "1e+07"), others as the stream writes them.
std::string Number(double value) {
  std::ostringstream s;
  if (value == std::floor(value) && std::abs(value) < 1e15)
    s << static_cast<long long>(value);
  else
    s << value;
  return s.str();
}

}  // namespace

Check Check::Positive() {
  Check c;
  c.kind_ = Kind::kPositive;
  return c;
}

Check Check::NonNegative() {
  Check c;
  c.kind_ = Kind::kNonNegative;
  return c;
}

Check Check::Range(double lo, double hi) {
  Check c;
  c.kind_ = Kind::kRange;
  c.lo_ = lo;
  c.hi_ = hi;
  return c;
}

Check Check::OmittedAtDefault() {
  Check c;
  c.omitted_at_default_ = true;
  return c;
}

Check Check::OneOf(std::vector<std::string> allowed) {
  Check c;
  c.kind_ = Kind::kOneOf;
  c.allowed_ = std::move(allowed);
  return c;
}

Check Check::FileName() {
  Check c;
  c.kind_ = Kind::kFileName;
  return c;
}

std::string Check::Describe() const {
  std::ostringstream s;
  switch (kind_) {
    case Kind::kNone:
      return "";
    case Kind::kPositive:
      return "positive";
    case Kind::kNonNegative:
      return "non-negative";
    case Kind::kRange:
      s << "in [" << Number(lo_) << ", " << Number(hi_) << "]";
      return s.str();
    case Kind::kFileName:
      return "usable as a file name (letters, digits, '_', '-', '.'; not starting with '.')";
    case Kind::kOneOf:
      s << "one of {";
      for (size_t i = 0; i < allowed_.size(); ++i) s << (i ? ", " : "") << allowed_[i];
      s << "}";
      return s.str();
  }
  return "";
}

bool Check::Accepts(double value) const {
  switch (kind_) {
    case Kind::kPositive:
      return value > 0.0;
    case Kind::kNonNegative:
      return value >= 0.0;
    case Kind::kRange:
      return value >= lo_ && value <= hi_;
    default:
      return true;
  }
}

bool Check::Accepts(const std::string& value) const {
  if (kind_ == Kind::kFileName)
    return !value.empty() && value[0] != '.' &&
           std::all_of(value.begin(), value.end(), [](char ch) {
             return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' ||
                    ch == '.';
           });
  if (kind_ != Kind::kOneOf) return true;
  return std::find(allowed_.begin(), allowed_.end(), value) != allowed_.end();
}

}  // namespace mtac::config
