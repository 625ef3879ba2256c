#pragma once
// An RFC 4180 CSV reader written for the tests alone, independent of the report's writer
// (report/results_table.h), so that a test of a CSV file checks it against the format, not
// against the module that wrote it. Quoted fields may hold commas, doubled quotes and line
// breaks; records end in LF or CRLF. Fails the test (REQUIRE) on malformed input.

#include <catch2/catch.hpp>

#include <string>
#include <vector>

namespace mtac::testing {

// All records, the header first.
inline std::vector<std::vector<std::string>> ReadCsvRecords(const std::string& text) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, field_started = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      REQUIRE(field.empty());  // a quote opens a field or is doubled inside one
      quoted = field_started = true;
    } else if (c == ',') {
      record.push_back(field);
      field.clear();
      field_started = true;
    } else if (c == '\n' || (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n')) {
      if (c == '\r') ++i;
      record.push_back(field);
      records.push_back(record);
      record.clear();
      field.clear();
      field_started = false;
    } else {
      field += c;
      field_started = true;
    }
  }
  REQUIRE_FALSE(quoted);
  if (field_started || !field.empty() || !record.empty()) {  // no newline after the last record
    record.push_back(field);
    records.push_back(record);
  }
  REQUIRE_FALSE(records.empty());
  for (const auto& r : records) REQUIRE(r.size() == records.front().size());
  return records;
}

}  // namespace mtac::testing
