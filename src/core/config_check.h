#pragma once
// A constraint on one config field, checked when a YAML layer sets the field, so that the error
// names the file that set the bad value: "FILE: grid.num_rows: expected a positive integer, got
// -3".

#include <optional>
#include <string>
#include <vector>

namespace mtac::config {

class Check {
 public:
  Check() = default;                         // no constraint beyond the type
  static Check Positive();                   // > 0
  static Check NonNegative();                // >= 0
  static Check Range(double lo, double hi);  // lo <= x <= hi
  static Check OneOf(std::vector<std::string> allowed);

  // The adjective for error messages: "positive", "non-negative", "in [0, 1]", "" for none.
  std::string Describe() const;
  // The message suffix for a violation, or nothing when the value passes.
  bool Accepts(double value) const;
  bool Accepts(const std::string& value) const;
  const std::vector<std::string>& allowed() const { return allowed_; }

 private:
  enum class Kind { kNone, kPositive, kNonNegative, kRange, kOneOf };
  Kind kind_ = Kind::kNone;
  double lo_ = 0.0;
  double hi_ = 0.0;
  std::vector<std::string> allowed_;
};

}  // namespace mtac::config
