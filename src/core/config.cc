#include "core/config.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace mtac::config {
namespace detail {

std::string DescribeNode(const YAML::Node& node) {
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  if (node.IsNull()) return "nothing";
  if (node.IsScalar()) return node.Scalar().empty() ? "an empty string" : node.Scalar();
  return "an undefined value";
}

bool ParseInt64(const std::string& text, int64_t& out) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end && begin != end;
}

bool ParseUint64(const std::string& text, uint64_t& out) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  if (begin != end && *begin == '-') return false;
  const auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end && begin != end;
}

bool ParseDouble(const std::string& text, double& out) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end && begin != end && std::isfinite(out);
}

bool ParseBool(const std::string& text, bool& out) {
  if (text == "true" || text == "True" || text == "TRUE") {
    out = true;
    return true;
  }
  if (text == "false" || text == "False" || text == "FALSE") {
    out = false;
    return true;
  }
  return false;
}

std::string Expectation(const std::string& noun, const Check& check) {
  const std::string adjective = check.Describe();
  if (!check.allowed().empty()) return adjective;  // "one of {a, b}"
  if (check.file_name()) return "a " + noun + " " + adjective;
  const auto article = [](const std::string& word) {
    return std::string("aeiou").find(word[0]) != std::string::npos ? "an " : "a ";
  };
  if (adjective.empty()) return article(noun) + noun;
  if (adjective.rfind("in [", 0) == 0) return article(noun) + noun + " " + adjective;
  return article(adjective) + adjective + " " + noun;
}

std::string FormatDouble(double value) {
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  std::string text(buffer, ptr);
  // Keep a decimal point so the value reads back as a number, not an integer-looking string.
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

}  // namespace detail

YamlReader::YamlReader(std::string source, std::string prefix, const YAML::Node& node)
    : source_(std::move(source)), prefix_(std::move(prefix)), node_(node) {}

void YamlReader::RejectUnknownKeys() const {
  if (!node_.IsMap()) return;
  for (const auto& item : node_) {
    const std::string key = item.first.Scalar();
    if (!seen_.count(key)) {
      std::string known;
      for (const auto& k : seen_) known += (known.empty() ? "" : ", ") + k;
      throw Error(source_ + ": " + Join(key) + ": unknown key (known keys here: " + known + ")");
    }
  }
}

void YamlReader::Fail(const std::string& path, const std::string& expected,
                      const YAML::Node& node) const {
  throw Error(source_ + ": " + (path.empty() ? "top level" : path) + ": expected " + expected +
              ", got " + detail::DescribeNode(node));
}

namespace {

// A key given twice in one mapping is an error naming both lines (YAML forbids it; yaml-cpp
// would keep the first and never check the second).
void CheckDuplicateKeys(const YAML::Node& node, const std::string& source) {
  if (node.IsSequence())
    for (const YAML::Node& item : node) CheckDuplicateKeys(item, source);
  if (!node.IsMap()) return;
  std::map<std::string, int> first_line;
  for (const auto& pair : node) {
    const std::string key = pair.first.IsScalar() ? pair.first.Scalar() : "?";
    const int line = pair.first.Mark().line + 1;
    if (const auto [it, inserted] = first_line.emplace(key, line); !inserted)
      throw Error(source + ": key '" + key + "' at line " + std::to_string(line) +
                  " repeats the one at line " + std::to_string(it->second));
    CheckDuplicateKeys(pair.second, source);
  }
}

}  // namespace

YAML::Node LoadYamlFile(const std::filesystem::path& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw Error(path.string() + ": not a regular file (" +
                (std::filesystem::is_directory(status) ? "a directory" : "a special file") +
                "); expected a YAML file");
  std::ifstream in(path);
  if (!in) throw Error(path.string() + ": cannot open file (" + std::strerror(errno) + ")");
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node node;
  try {
    node = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw Error(path.string() + ": YAML syntax error at line " + std::to_string(e.mark.line + 1) +
                ", column " + std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (node.IsNull())  // nothing but blank lines and comments: surely not what was meant
    throw Error(path.string() + ": empty; expected a YAML map of settings");
  CheckDuplicateKeys(node, path.string());
  return node;
}

void CheckProfileSections(const YAML::Node& profile, const std::string& source) {
  if (!profile.IsDefined() || profile.IsNull()) return;
  if (!profile.IsMap())
    throw Error(source + ": expected a mapping of stage sections, got " +
                detail::DescribeNode(profile));
  for (const auto& pair : profile) {
    const std::string key = pair.first.Scalar();
    if (std::find(kProfileSections.begin(), kProfileSections.end(), key) ==
        kProfileSections.end()) {
      std::string known;
      for (const auto& k : kProfileSections) known += (known.empty() ? "" : ", ") + k;
      throw Error(source + ": " + key + ": unknown section (known sections: " + known + ")");
    }
  }
}

YAML::Node ParseSetOverride(const std::string& assignment) {
  const size_t eq = assignment.find('=');
  const std::string source = "--set " + assignment;
  if (eq == std::string::npos || eq == 0) throw Error(source + ": expected key.path=value");
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(source + ": value is not valid YAML: " + e.msg);
  }
  std::vector<std::string> keys;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    keys.push_back(path.substr(start, dot - start));
    if (keys.back().empty()) throw Error(source + ": expected key.path=value");
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  YAML::Node root(YAML::NodeType::Map);
  YAML::Node leaf = value;
  for (size_t i = keys.size(); i-- > 0;) {
    YAML::Node map(YAML::NodeType::Map);
    map[keys[i]] = leaf;
    leaf = map;
  }
  return leaf;
}

}  // namespace mtac::config
