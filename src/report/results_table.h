#pragma once
// A results table (a header and rows of text cells) and its three renderings: Markdown (GitHub
// pipe table), LaTeX (a `table` float with a boxed `tabular`, the layout of the paper's Tables
// I-III) and CSV (RFC 4180: fields with commas, quotes or line breaks are quoted, quotes doubled),
// plus a CSV reader that gives back exactly the cells written.

#include <filesystem>
#include <string>
#include <vector>

namespace mtac::report {

enum class Align { kLeft, kRight };

struct Table {
  std::string caption;              // LaTeX caption (Markdown and CSV leave it out)
  std::string label;                // LaTeX \label, empty for none
  std::vector<std::string> header;  // column names
  std::vector<Align> align;         // one per column; empty means all left-aligned
  std::vector<std::vector<std::string>> rows;

  // Appends a row; throws mtac::Error unless it has one cell per header column.
  void AddRow(std::vector<std::string> row);
};

std::string ToMarkdown(const Table& table);
std::string ToLatex(const Table& table);
std::string ToCsv(const Table& table);

// Escapes LaTeX's special characters (\ & % $ # _ { } ~ ^) for text mode.
std::string EscapeLatex(const std::string& text);
// Escapes '|' and replaces line breaks by spaces, so the text stays one Markdown table cell.
std::string EscapeMarkdownCell(const std::string& text);

}  // namespace mtac::report
