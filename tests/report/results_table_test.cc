// Results tables: Markdown, LaTeX and CSV rendering; the CSV reads back to the same cells.

#include "report/results_table.h"

#include <catch2/catch.hpp>

#include "core/error.h"
#include "csv_reader.h"
#include "test_util.h"

using namespace mtac::report;

namespace {

Table Sample() {
  Table t;
  t.caption = "Stairs: 100% difficulty & more";
  t.label = "tab:stairs";
  t.header = {"Policy", "C.R.", "95% CI", "note"};
  t.align = {Align::kLeft, Align::kRight, Align::kRight, Align::kLeft};
  t.AddRow({"MTAC", "80%", "[49%, 94%]", "plain"});
  t.AddRow({"Generalized PPO", "13%", "[4%, 36%]", "says \"hi\", twice"});
  t.AddRow({"a|b", "", " padded ", "two\nlines"});
  return t;
}

}  // namespace

TEST_CASE("CSV round-trips every cell, including commas, quotes and line breaks", "[eval][table]") {
  const Table t = Sample();
  const std::string csv = ToCsv(t);
  CHECK(csv.find("\"[49%, 94%]\"") != std::string::npos);
  CHECK(csv.find("\"says \"\"hi\"\", twice\"") != std::string::npos);
  // Read back by the tests' own RFC 4180 reader (tests/csv_reader.h).
  const auto back = mtac::testing::ReadCsvRecords(csv);
  REQUIRE(back.size() == 1 + t.rows.size());
  CHECK(back.front() == t.header);
  CHECK(std::vector<std::vector<std::string>>(back.begin() + 1, back.end()) == t.rows);
  // A one-column table with an empty cell keeps its row.
  Table single;
  single.header = {"only"};
  single.AddRow({""});
  single.AddRow({"x"});
  CHECK(mtac::testing::ReadCsvRecords(ToCsv(single)) ==
        std::vector<std::vector<std::string>>{{"only"}, {""}, {"x"}});
}

TEST_CASE("A row of the wrong width is an error", "[eval][table]") {
  Table t;
  t.header = {"a", "b"};
  CHECK_THROWS_AS(t.AddRow({"1"}), mtac::Error);
}

TEST_CASE("LaTeX escapes special characters and keeps the paper's boxed layout", "[eval][table]") {
  CHECK(EscapeLatex("100%") == "100\\%");
  CHECK(EscapeLatex("a_b & c#$") == "a\\_b \\& c\\#\\$");
  CHECK(EscapeLatex("{x}~^\\") == "\\{x\\}\\textasciitilde{}\\textasciicircum{}\\textbackslash{}");
  const std::string tex = ToLatex(Sample());
  CHECK(tex.find("\\caption{Stairs: 100\\% difficulty \\& more}") != std::string::npos);
  CHECK(tex.find("\\label{tab:stairs}") != std::string::npos);
  CHECK(tex.find("\\begin{tabular}{|l|r|r|l|} \\hline") != std::string::npos);
  CHECK(tex.find(" Policy & C.R. & 95\\% CI & note \\\\ \\hline\n") != std::string::npos);
  CHECK(tex.find(" MTAC & 80\\% & [49\\%, 94\\%] & plain \\\\ \\hline\n") != std::string::npos);
  CHECK(tex.find("100%") == std::string::npos);  // no unescaped percent sign anywhere
}

TEST_CASE("Markdown is a pipe table with one line per row", "[eval][table]") {
  const std::string md = ToMarkdown(Sample());
  CHECK(md.rfind("| Policy | C.R. | 95% CI | note |\n|---|---:|---:|---|\n", 0) == 0);
  CHECK(md.find("| MTAC | 80% | [49%, 94%] | plain |\n") != std::string::npos);
  CHECK(md.find("| a\\|b |  |  padded  | two lines |\n") != std::string::npos);
  size_t lines = 0;
  for (char c : md) lines += c == '\n';
  CHECK(lines == 2 + 3);
}
