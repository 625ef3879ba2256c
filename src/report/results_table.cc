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

Table ParseCsv(const std::string& text, const std::string& source) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool in_quotes = false;
  bool field_started = false;  // the record has at least one field (possibly empty)
  int line = 1;
  int quote_line = 0;
  const auto end_field = [&] {
    record.push_back(std::move(field));
    field.clear();
    field_started = true;
  };
  const auto end_record = [&] {
    if (field_started || !field.empty()) end_field();
    if (!record.empty()) records.push_back(std::move(record));
    record.clear();
    field_started = false;
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        in_quotes = false;
      } else {
        if (c == '\n') ++line;
        field += c;
      }
    } else if (c == '"' && field.empty()) {
      in_quotes = true;
      field_started = true;
      quote_line = line;
    } else if (c == ',') {
      end_field();
    } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
      // CRLF: the '\n' ends the record
    } else if (c == '\n') {
      end_record();
      ++line;
    } else {
      field += c;
    }
  }
  if (in_quotes)
    throw Error(source + ": line " + std::to_string(quote_line) + ": unterminated quoted field");
  end_record();
  if (records.empty()) throw Error(source + ": empty CSV (no header)");
  Table table;
  table.header = std::move(records[0]);
  for (size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != table.header.size())
      throw Error(source + ": record " + std::to_string(r + 1) + " has " +
                  std::to_string(records[r].size()) + " fields, expected " +
                  std::to_string(table.header.size()));
    table.rows.push_back(std::move(records[r]));
  }
  return table;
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
