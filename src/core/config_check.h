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
  // A name that becomes part of a file path (a policy's or a sweep's default output): not empty,
  // letters, digits, '_', '-' and '.' only, not starting with '.'.
  static Check FileName();
  // A section added after artifacts were made from configs without it: written out (ToYaml, and
  // so every fingerprint built from it) only when it differs from its default, so those
  // artifacts stay up to date while it keeps its default. For sections with operator== only
  // (their default is T{}); new scalar keys go into such a section.
  static Check OmittedAtDefault();
  // The same check on a [min, max] pair, which must also have min <= max (ranges such as
  // commands.lin_vel_x_mps or domain_rand.friction_range); Check().MinMax() for no other bound.
  Check MinMax() const {
    Check c = *this;
    c.min_max_ = true;
    return c;
  }

  // The adjective for error messages: "positive", "non-negative", "in [0, 1]", "" for none.
  std::string Describe() const;
  // The message suffix for a violation, or nothing when the value passes.
  bool Accepts(double value) const;
  bool Accepts(const std::string& value) const;
  const std::vector<std::string>& allowed() const { return allowed_; }
  bool omitted_at_default() const { return omitted_at_default_; }
  bool min_max() const { return min_max_; }
  // Whether it bounds the value on both sides (a range).
  bool bounded() const { return kind_ == Kind::kRange; }
  bool file_name() const { return kind_ == Kind::kFileName; }

 private:
  enum class Kind { kNone, kPositive, kNonNegative, kRange, kOneOf, kFileName };
  Kind kind_ = Kind::kNone;
  double lo_ = 0.0;
  double hi_ = 0.0;
  std::vector<std::string> allowed_;
  bool omitted_at_default_ = false;
  bool min_max_ = false;
};

}  // namespace mtac::config
