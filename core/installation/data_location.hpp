#pragma once
// Where octamp reads its data (models/ and scenarios/) from: found at run time, so that a build
// tree, an installed prefix and a moved prefix all work, and an installed octamp never reads the
// source tree it was built from.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace octamp::installation {

/// A folder holding models/ and scenarios/, and how it was found.
struct DataLocation {
  std::filesystem::path root;
  std::string found_by;  ///< "--data-dir", "OCTAMP_DATA_DIR", "beside the executable", "the configured prefix"
};

/// No usable data folder; the message names every place looked at and how to point octamp at one.
class DataNotFound : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The folder given explicitly (the command line's --data-dir); it wins over everything else.
/// An empty path clears it.
void set_data_dir(const std::filesystem::path& dir);

/// Finds the data, in this order: the folder set by set_data_dir(); $OCTAMP_DATA_DIR;
/// share/octamp in the running executable's folder or one or two folders above it (installed:
/// <prefix>/bin/../share/octamp; a build tree: <build>/share/octamp, whose entries link to the
/// source's models/ and scenarios/); the data folder of the prefix configured at build time.
/// A folder named explicitly (option or variable) that holds no data is an error, never a reason
/// to look elsewhere: a typo must not silently run another copy's scenes.
[[nodiscard]] DataLocation locate_data();

/// locate_data().root.
[[nodiscard]] std::filesystem::path data_dir();

/// Whether `dir` holds octamp's data (both models/ and scenarios/ folders).
[[nodiscard]] bool holds_data(const std::filesystem::path& dir);

}  // namespace octamp::installation
