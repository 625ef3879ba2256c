#include "report/results_table.h"

#include <fstream>
#include <system_error>

#include "core/error.h"

namespace mtac::report {
namespace {

Align AlignOf(const Table& table, size_t column) {
  return column < table.align.size() ? table.align[column] : Align::kLeft;
}

void CheckShape(const Table& table) {
  if (!table.align.empty() && table.align.size() != table.header.size())
    throw Error("table '" + table.caption + "': " + std::to_string(table.align.size()) +
                " alignments for " + std::to_string(table.header.size()) + " columns");
}

std::string CsvField(const std::string& text) {
  const bool quote = text.find_first_of(",\"\r\n") != std::string::npos ||
                     (!text.empty() && (text.front() == ' ' || text.back() == ' '));
  if (!quote) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

void AppendCsvRecord(std::string& out, const std::vector<std::string>& cells) {
  if (cells.size() == 1 && cells[0].empty()) {  // an empty line would read back as no record
    out += "\"\"\n";
    return;
  }
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i) out += ',';
    out += CsvField(cells[i]);
  }
  out += "\n";
}

void AppendMarkdownRow(std::string& out, const std::vector<std::string>& cells) {
  out += "|";
  for (const auto& cell : cells) {
    out += ' ';
    out += EscapeMarkdownCell(cell);
    out += " |";
  }
  out += "\n";
}

void AppendLatexRow(std::string& out, const std::vector<std::string>& cells) {
  out += " ";
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i) out += " & ";
    out += EscapeLatex(cells[i]);
  }
  out += " \\\\ \\hline\n";
}

}  // namespace

void Table::AddRow(std::vector<std::string> row) {
  if (row.size() != header.size())
    throw Error("table '" + caption + "': a row of " + std::to_string(row.size()) + " cells for " +
                std::to_string(header.size()) + " columns");
  rows.push_back(std::move(row));
}

std::string ToMarkdown(const Table& table) {
  CheckShape(table);
  std::string out;
  AppendMarkdownRow(out, table.header);
  out += "|";
  for (size_t c = 0; c < table.header.size(); ++c)
    out += AlignOf(table, c) == Align::kRight ? "---:|" : "---|";
  out += "\n";
  for (const auto& row : table.rows) AppendMarkdownRow(out, row);
  return out;
}

std::string ToLatex(const Table& table) {
  CheckShape(table);
  std::string columns = "|";
  for (size_t c = 0; c < table.header.size(); ++c)
    columns += AlignOf(table, c) == Align::kRight ? "r|" : "l|";
  std::string out = "\\begin{table}[]\n";
  if (!table.caption.empty()) out += "\\caption{" + EscapeLatex(table.caption) + "}\n";
  if (!table.label.empty()) out += "\\label{" + table.label + "}\n";
  out += "\\begin{tabular}{" + columns + "} \\hline\n";
  AppendLatexRow(out, table.header);
  for (const auto& row : table.rows) AppendLatexRow(out, row);
  out += "\\end{tabular}\n\\end{table}\n";
  return out;
}

std::string ToCsv(const Table& table) {
  std::string out;
  AppendCsvRecord(out, table.header);
  for (const auto& row : table.rows) AppendCsvRecord(out, row);
  return out;
}

std::string EscapeLatex(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '\\':
        out += "\\textbackslash{}";
        break;
      case '&':
      case '%':
      case '$':
      case '#':
      case '_':
      case '{':
      case '}':
        out += '\\';
        out += c;
        break;
      case '~':
        out += "\\textasciitilde{}";
        break;
      case '^':
        out += "\\textasciicircum{}";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string EscapeMarkdownCell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace mtac::report
