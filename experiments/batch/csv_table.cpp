#include "experiments/batch/csv_table.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

namespace octamp::experiments {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string csv_row(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    out += csv_field(fields[i]);
  }
  return out + "\n";
}

std::optional<std::size_t> CsvTable::find_column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  return std::nullopt;
}

std::size_t CsvTable::column(const std::string& name) const {
  if (const auto i = find_column(name)) return *i;
  throw CsvError(file + ": no column '" + name + "' in the header");
}

double CsvTable::number(std::size_t row, std::size_t col) const {
  const std::string& f = rows.at(row).at(col);
  try {
    std::size_t used = 0;
    const double v = std::stod(f, &used);
    if (used == f.size()) return v;
  } catch (const std::exception&) {
  }
  throw CsvError(file + ":" + std::to_string(lines.at(row)) + ": column '" + header.at(col) + "' holds '" + f +
                 "', not a number");
}

long long CsvTable::integer(std::size_t row, std::size_t col) const {
  const std::string& f = rows.at(row).at(col);
  long long v = 0;
  const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  if (ec != std::errc() || end != f.data() + f.size())
    throw CsvError(file + ":" + std::to_string(lines.at(row)) + ": column '" + header.at(col) + "' holds '" + f +
                   "', not an integer");
  return v;
}

CsvTable parse_csv(const std::string& text, const std::string& file, bool drop_incomplete_tail) {
  CsvTable t;
  t.file = file;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false;
  bool field_started = false;
  int line = 1;
  int row_line = 1;
  auto end_row = [&] {
    row.push_back(std::move(field));
    field.clear();
    field_started = false;
    if (t.header.empty()) {
      t.header = std::move(row);
    } else {
      if (row.size() != t.header.size())
        throw CsvError(file + ":" + std::to_string(row_line) + ": " + std::to_string(row.size()) + " fields, the header has " +
                       std::to_string(t.header.size()));
      t.rows.push_back(std::move(row));
      t.lines.push_back(row_line);
    }
    row.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    switch (c) {
      case '"':
        if (field_started) throw CsvError(file + ":" + std::to_string(line) + ": a quote inside an unquoted field");
        quoted = true;
        field_started = true;
        break;
      case ',':
        row.push_back(std::move(field));
        field.clear();
        field_started = false;
        break;
      case '\r':
        break;
      case '\n':
        end_row();
        ++line;
        row_line = line;
        break;
      default:
        field += c;
        field_started = true;
    }
  }
  if (quoted || field_started || !row.empty()) {
    if (!drop_incomplete_tail)
      throw CsvError(file + ":" + std::to_string(row_line) + ": the last row is cut short (no line end)");
  }
  if (t.header.empty()) throw CsvError(file + ": empty, no header");
  return t;
}

CsvTable read_csv(const std::string& path, bool drop_incomplete_tail) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CsvError(path + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_csv(s.str(), path, drop_incomplete_tail);
}

}  // namespace octamp::experiments
