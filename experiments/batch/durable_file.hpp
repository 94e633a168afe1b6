#pragma once
// Writes that survive a kill -9 or a full disk without leaving half a row behind: a batch's
// rows are appended and fsync'd one problem at a time, its summaries replaced atomically
// (write a temporary file, fsync, rename). POSIX only; no MuJoCo.

#include <cstdint>
#include <stdexcept>
#include <string>

namespace octamp::experiments {

/// A file operation that failed; the message names the path and the system's reason
/// (e.g. "No space left on device").
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Appends `text` and fsyncs. On a short write (disk full) the file is cut back to its former
/// length before the error is thrown, so it never holds part of `text`.
void append_durably(const std::string& path, const std::string& text);

/// Replaces `path` with `text` atomically: readers see the old or the new file, never a mix.
void write_atomically(const std::string& path, const std::string& text);

/// Cuts a file to `length` bytes and fsyncs it.
void truncate_durably(const std::string& path, std::uintmax_t length);

/// fsyncs a file written by someone else (e.g. SQLite's VACUUM INTO).
void sync_file(const std::string& path);

/// fsyncs a folder, so that a rename or a new file in it survives a crash.
void sync_directory(const std::string& path);

/// The whole file. @throws FileError when it cannot be read.
[[nodiscard]] std::string read_text_file(const std::string& path);

}  // namespace octamp::experiments
