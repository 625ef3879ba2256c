#pragma once
// Typed, strict YAML configuration.
//
// A config section is a struct with in-class defaults and one member template that lists its
// fields once, with a constraint for each where one applies:
//
//   struct GridConfig {
//     int num_rows = 10;        // number of difficulty levels
//     double tile_length_m = 8.0;
//     template <class V> void Visit(V& v) {
//       v("num_rows", num_rows, Check::Positive());
//       v("tile_length_m", tile_length_m, Check::Positive());
//     }
//   };
//
// The same list drives reading (YamlReader) and writing (YamlWriter), so they cannot drift apart.
// Loading is layered: struct defaults, then the stage's section of an optional profile file, then
// the experiment file, then any number of "--set key.path=value" overrides. Each layer is strict:
// an unknown key, a wrong type or a value outside its constraint is an mtac::Error of one line,
// "FILE: key.path: expected a positive integer, got -3". A section may also define
// `std::string Validate() const` for cross-field checks (empty string = valid), run once after all
// layers. Fields may be bool, integers, floating point, std::string, std::vector and std::array of
// those or of sections, and nested sections.

#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/config_check.h"
#include "core/error.h"

namespace mtac::config {

class YamlReader;

// A struct is a config section when it lists its fields through Visit.
template <class T>
concept Section = requires(T& t, YamlReader& r) {
  t.Visit(r);
};

template <class T>
concept HasValidate = requires(const T& t) {
  { t.Validate() } -> std::convertible_to<std::string>;
};

namespace detail {

template <class T>
struct IsVector : std::false_type {};
template <class T, class A>
struct IsVector<std::vector<T, A>> : std::true_type {};
template <class T>
struct IsArray : std::false_type {};
template <class T, size_t N>
struct IsArray<std::array<T, N>> : std::true_type {};

// Whether `a == b` compiles for T all the way down (std::vector's operator== is declared for any
// element type, so std::equality_comparable alone says yes for a vector of sections without one).
template <class T>
constexpr bool ComparableAllTheWay() {
  if constexpr (IsVector<T>::value || IsArray<T>::value)
    return ComparableAllTheWay<typename T::value_type>();
  else
    return std::equality_comparable<T>;
}
template <class T>
inline constexpr bool kComparable = ComparableAllTheWay<T>();

// What a node is, for "got ..." in error messages: the scalar text, "a list" or "a map".
std::string DescribeNode(const YAML::Node& node);
// Parses a whole scalar as the given type; false when the text is not exactly such a value.
bool ParseInt64(const std::string& text, int64_t& out);
bool ParseUint64(const std::string& text, uint64_t& out);
bool ParseDouble(const std::string& text, double& out);
// The largest magnitude a floating-point config value may have, and how messages say so.
inline constexpr double kMaxMagnitude = 1e9;
inline constexpr char kMagnitudeNote[] = " (at most 1e9 in magnitude)";
bool ParseBool(const std::string& text, bool& out);
// "a positive integer", "a number in [0, 1]", "one of {a, b}".
std::string Expectation(const std::string& noun, const Check& check);
// Shortest text that reads back as the same double.
std::string FormatDouble(double value);

}  // namespace detail

// Reads one YAML map into a section, rejecting keys the section does not list.
class YamlReader {
 public:
  // `source` names the layer in errors (a file path or "--set k=v"); `prefix` is the dotted path
  // of `node` inside the whole config ("" at the top).
  YamlReader(std::string source, std::string prefix, const YAML::Node& node);

  template <class T>
  void operator()(const char* key, T& value, const Check& check = {}) {
    seen_.insert(key);
    const YAML::Node child = node_[key];
    if (!child.IsDefined()) return;  // not set in this layer: keep the current value
    ReadValue(child, value, Join(key), check);
  }

  // Throws for the first key in the node that no field read.
  void RejectUnknownKeys() const;

  template <Section T>
  void ReadSection(const YAML::Node& node, T& value, const std::string& path) {
    if (node.IsNull()) return;  // "key:" with nothing after it sets nothing
    if (!node.IsMap()) Fail(path, "a map", node);
    YamlReader nested(source_, path, node);
    value.Visit(nested);
    nested.RejectUnknownKeys();
  }

 private:
  std::string Join(const std::string& key) const {
    return prefix_.empty() ? key : prefix_ + "." + key;
  }
  [[noreturn]] void Fail(const std::string& path, const std::string& expected,
                         const YAML::Node& node) const;

  template <class T>
  void ReadValue(const YAML::Node& node, T& value, const std::string& path, const Check& check) {
    if constexpr (Section<T>) {
      ReadSection(node, value, path);
    } else if constexpr (std::is_same_v<T, bool>) {
      if (!node.IsScalar() || !detail::ParseBool(node.Scalar(), value))
        Fail(path, "true or false", node);
    } else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) {
      int64_t v = 0;
      const std::string expected = detail::Expectation("integer", check);
      if (!node.IsScalar() || !detail::ParseInt64(node.Scalar(), v)) Fail(path, expected, node);
      if (v < static_cast<int64_t>(std::numeric_limits<T>::min()) ||
          v > static_cast<int64_t>(std::numeric_limits<T>::max()) ||
          !check.Accepts(static_cast<double>(v)))
        Fail(path, expected, node);
      value = static_cast<T>(v);
    } else if constexpr (std::is_integral_v<T>) {
      uint64_t v = 0;
      const std::string expected = detail::Expectation("non-negative integer", check);
      if (!node.IsScalar() || !detail::ParseUint64(node.Scalar(), v)) Fail(path, expected, node);
      if (v > static_cast<uint64_t>(std::numeric_limits<T>::max()) ||
          !check.Accepts(static_cast<double>(v)))
        Fail(path, expected, node);
      value = static_cast<T>(v);
    } else if constexpr (std::is_floating_point_v<T>) {
      double v = 0.0;
      // Finite, and never beyond detail::kMaxMagnitude: no physical quantity, gain or scale here
      // is meaningful there, and such values only overflow or exhaust memory downstream.
      const std::string expected =
          detail::Expectation("number", check) + (check.bounded() ? "" : detail::kMagnitudeNote);
      if (!node.IsScalar() || !detail::ParseDouble(node.Scalar(), v) || !check.Accepts(v) ||
          std::abs(v) > detail::kMaxMagnitude)
        Fail(path, expected, node);
      value = static_cast<T>(v);
    } else if constexpr (std::is_same_v<T, std::string>) {
      const std::string expected = detail::Expectation("string", check);
      if (!node.IsScalar() || !check.Accepts(node.Scalar())) Fail(path, expected, node);
      value = node.Scalar();
    } else if constexpr (detail::IsVector<T>::value) {
      if (!node.IsSequence()) Fail(path, "a list", node);
      T result(node.size());
      for (size_t i = 0; i < node.size(); ++i)
        ReadValue(node[i], result[i], path + "[" + std::to_string(i) + "]", check);
      value = std::move(result);
    } else if constexpr (detail::IsArray<T>::value) {
      if (!node.IsSequence() || node.size() != value.size())
        Fail(path, "a list of " + std::to_string(value.size()) + " values", node);
      for (size_t i = 0; i < value.size(); ++i)
        ReadValue(node[i], value[i], path + "[" + std::to_string(i) + "]", check);
      if constexpr (std::is_arithmetic_v<typename T::value_type>)
        if (check.min_max() && value.size() == 2 && value[0] > value[1]) {
          std::ostringstream got;
          got << "[" << value[0] << ", " << value[1] << "]";
          throw Error(source_ + ": " + path + ": expected a [min, max] pair with min <= max, got " +
                      got.str());
        }
    } else {
      static_assert(sizeof(T) == 0, "unsupported config field type");
    }
  }

  std::string source_;
  std::string prefix_;
  YAML::Node node_;
  std::set<std::string> seen_;
};

// The value at which a Check::OmittedAtDefault() section is left out: what a file without it
// means. That is T::Legacy() when the section defines one (a section whose default changed when
// it was added: files from before it meant the legacy value), else its default T{}.
template <class T>
T OmittedValue() {
  if constexpr (requires { T::Legacy(); }) {
    return T::Legacy();
  } else {
    return T{};
  }
}

// Sets every Check::OmittedAtDefault() section to OmittedValue(), recursively: the starting
// point for reading a config stored inside an artifact, whose text leaves such sections out
// exactly when they had that value.
class OmittedValuePreset {
 public:
  template <class T>
  void operator()(const char*, T& value, const Check& check = {}) {
    if constexpr (Section<T> && detail::kComparable<T>) {
      if (check.omitted_at_default()) {
        value = OmittedValue<T>();
        return;
      }
    }
    if constexpr (Section<T>) value.Visit(*this);
  }
};

// Emits a section as a YAML map, in field order.
class YamlWriter {
 public:
  explicit YamlWriter(YAML::Emitter& out) : out_(out) {}

  template <class T>
  void operator()(const char* key, const T& value, const Check& check = {}) {
    // A section's default is T{} (its in-class initializers); a scalar's is not known here.
    if constexpr (Section<T> && detail::kComparable<T>) {
      if (check.omitted_at_default() && value == OmittedValue<T>()) return;
    } else {
      if (check.omitted_at_default())
        throw Error(std::string("config: ") + key +
                    ": Check::OmittedAtDefault() needs a section with operator==");
    }
    out_ << YAML::Key << key << YAML::Value;
    Write(value);
  }

  template <class T>
  void Write(const T& value) {
    if constexpr (Section<T>) {
      out_ << YAML::BeginMap;
      const_cast<T&>(value).Visit(*this);
      out_ << YAML::EndMap;
    } else if constexpr (std::is_same_v<T, bool>) {
      out_ << (value ? "true" : "false");
    } else if constexpr (std::is_integral_v<T>) {
      out_ << std::to_string(value);
    } else if constexpr (std::is_floating_point_v<T>) {
      out_ << detail::FormatDouble(static_cast<double>(value));
    } else if constexpr (std::is_same_v<T, std::string>) {
      out_ << YAML::DoubleQuoted << value;
    } else if constexpr (detail::IsVector<T>::value || detail::IsArray<T>::value) {
      const bool scalars = !Section<typename T::value_type>;
      out_ << (scalars ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
      for (const auto& element : value) Write(element);
      out_ << YAML::EndSeq;
    } else {
      static_assert(sizeof(T) == 0, "unsupported config field type");
    }
  }

 private:
  YAML::Emitter& out_;
};

// Reads a YAML map (`node`, from `source`) into `value`, strictly.
template <Section T>
void ReadNode(const YAML::Node& node, const std::string& source, T& value) {
  YamlReader reader(source, "", YAML::Node());
  reader.ReadSection(node, value, "");
}

// Loads a YAML file (empty file = empty map); errors name the file.
YAML::Node LoadYamlFile(const std::filesystem::path& path);
// Parses "a.b.c=value" into a nested map {a: {b: {c: value}}} with `value` read as YAML.
YAML::Node ParseSetOverride(const std::string& assignment);

// The fully resolved config as YAML text.
template <Section T>
std::string ToYaml(const T& value) {
  YAML::Emitter out;
  YamlWriter writer(out);
  writer.Write(value);
  return std::string(out.c_str()) + "\n";
}

// The sections a profile file may have, one per stage that reads a profile.
inline const std::vector<std::string> kProfileSections = {"terrain", "train_expert", "train_high",
                                                          "evaluate"};
// A profile must be a mapping of those sections only; throws mtac::Error naming `source` and the
// unknown section (a misspelt section would otherwise be ignored).
void CheckProfileSections(const YAML::Node& profile, const std::string& source);

// What to load, in layer order.
struct LoadRequest {
  std::filesystem::path config_path;                  // the experiment file
  std::optional<std::filesystem::path> profile_path;  // read before the experiment file
  std::string profile_section;                        // this stage's section in the profile
  std::vector<std::string> sets;                      // "key.path=value", applied last, in order
};

template <Section T>
T Load(const LoadRequest& request) {
  T value{};
  if (request.profile_path) {
    const YAML::Node profile = LoadYamlFile(*request.profile_path);
    CheckProfileSections(profile, request.profile_path->string());
    const YAML::Node section = profile[request.profile_section];
    if (section.IsDefined())
      ReadNode(section, request.profile_path->string() + ": " + request.profile_section, value);
  }
  ReadNode(LoadYamlFile(request.config_path), request.config_path.string(), value);
  for (const auto& set : request.sets) ReadNode(ParseSetOverride(set), "--set " + set, value);
  if constexpr (HasValidate<T>) {
    const std::string problem = value.Validate();
    if (!problem.empty()) throw Error(request.config_path.string() + ": " + problem);
  }
  return value;
}

namespace detail {
template <Section T>
T ReadText(T value, const std::string& text, const std::string& source) {
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(source + ": YAML syntax error: " + e.msg);
  }
  ReadNode(node, source, value);
  if constexpr (HasValidate<T>) {
    const std::string problem = value.Validate();
    if (!problem.empty()) throw Error(source + ": " + problem);
  }
  return value;
}
}  // namespace detail

// Parses YAML text into a section, from its defaults (tests, configs given as text).
template <Section T>
T LoadFromText(const std::string& text, const std::string& source) {
  return detail::ReadText(T{}, text, source);
}

// Parses the config stored inside an artifact (ToYaml's text, possibly from an older mtac): a
// Check::OmittedAtDefault() section it leaves out had its OmittedValue(), which for a section
// with Legacy() is not the current default.
template <Section T>
T LoadStoredConfig(const std::string& text, const std::string& source) {
  T value{};
  OmittedValuePreset preset;
  value.Visit(preset);
  return detail::ReadText(std::move(value), text, source);
}

}  // namespace mtac::config
