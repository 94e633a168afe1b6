#pragma once
// RFC 4180 CSV, the format of a batch's tables: fields with commas, quotes or newlines are
// quoted, quotes doubled. Read back with the file and line of any malformed row.

#include <cstddef>
#include <stdexcept>
#include <optional>
#include <string>
#include <vector>

namespace octamp::experiments {

/// A CSV file that does not parse or lacks a column; the message names file, line and cause.
class CsvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One field, quoted when it needs to be.
[[nodiscard]] std::string csv_field(const std::string& text);
/// One row with its line end.
[[nodiscard]] std::string csv_row(const std::vector<std::string>& fields);

/// A parsed CSV file: its header and rows, every row as wide as the header.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  ///< first line of each row in the file (1-based), for messages
  std::string file;

  /// Index of a column. @throws CsvError naming the file when it is missing.
  [[nodiscard]] std::size_t column(const std::string& name) const;
  /// Index of a column, or nothing when the header lacks it.
  [[nodiscard]] std::optional<std::size_t> find_column(const std::string& name) const;
  /// A field read as a number. @throws CsvError naming file, line and column.
  [[nodiscard]] double number(std::size_t row, std::size_t column) const;
  [[nodiscard]] long long integer(std::size_t row, std::size_t column) const;
};

/// Parses `text` (named `file` in errors). An incomplete last line (no line end) is an error
/// unless `drop_incomplete_tail`, when it is ignored: a row cut short by a kill.
[[nodiscard]] CsvTable parse_csv(const std::string& text, const std::string& file, bool drop_incomplete_tail = false);

/// Reads and parses a file. @throws CsvError (also when it cannot be read).
[[nodiscard]] CsvTable read_csv(const std::string& path, bool drop_incomplete_tail = false);

}  // namespace octamp::experiments
