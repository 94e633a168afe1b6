#include "experiments/batch/durable_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace octamp::experiments {

namespace {

[[noreturn]] void fail(const std::string& what, const std::string& path, int err) {
  throw FileError(what + " " + path + ": " + std::strerror(err));
}

/// Closes a descriptor on every path out.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

void write_all(int fd, const std::string& text, const std::string& path) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot write", path, errno);
    }
    if (n == 0) fail("cannot write", path, ENOSPC);
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

void append_durably(const std::string& path, const std::string& text) {
  Fd f{::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644)};
  if (f.fd < 0) fail("cannot open", path, errno);
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) fail("cannot stat", path, errno);
  try {
    write_all(f.fd, text, path);
    if (::fsync(f.fd) != 0) fail("cannot sync", path, errno);
  } catch (const FileError&) {
    // no half row survives: back to the length before this append
    if (::ftruncate(f.fd, st.st_size) == 0) (void)::fsync(f.fd);
    throw;
  }
}

void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    Fd f{::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644)};
    if (f.fd < 0) fail("cannot create", tmp, errno);
    try {
      write_all(f.fd, text, tmp);
      if (::fsync(f.fd) != 0) fail("cannot sync", tmp, errno);
    } catch (const FileError&) {
      ::unlink(tmp.c_str());
      throw;
    }
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail("cannot rename " + tmp + " to", path, err);
  }
  sync_directory(std::filesystem::path(path).parent_path().empty() ? "." : std::filesystem::path(path).parent_path().string());
}

void truncate_durably(const std::string& path, std::uintmax_t length) {
  Fd f{::open(path.c_str(), O_WRONLY | O_CLOEXEC)};
  if (f.fd < 0) fail("cannot open", path, errno);
  if (::ftruncate(f.fd, static_cast<off_t>(length)) != 0) fail("cannot truncate", path, errno);
  if (::fsync(f.fd) != 0) fail("cannot sync", path, errno);
}

void sync_file(const std::string& path) {
  Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (f.fd < 0) fail("cannot open", path, errno);
  if (::fsync(f.fd) != 0) fail("cannot sync", path, errno);
}

void sync_directory(const std::string& path) {
  Fd f{::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)};
  if (f.fd < 0) fail("cannot open folder", path, errno);
  if (::fsync(f.fd) != 0 && errno != EINVAL) fail("cannot sync folder", path, errno);
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError("cannot read " + path + ": " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace octamp::experiments
