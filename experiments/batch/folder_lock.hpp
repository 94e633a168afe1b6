#pragma once
// An exclusive claim on a batch folder while a batch writes it: two octamps resuming one batch
// would interleave rows and overwrite each other's checkpoints.

#include <filesystem>
#include <stdexcept>

namespace octamp::experiments {

/// Another process holds the folder; the message names its pid.
class FolderBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// flock() on DIR/.octamp-lock for the life of this object. The runs forked while it is held
/// share the claim; the kernel releases it when the last of them exits, also after kill -9.
class FolderLock {
 public:
  /// @throws FolderBusy when another process holds it, std::runtime_error when the lock file
  /// cannot be created.
  explicit FolderLock(const std::filesystem::path& dir);
  ~FolderLock();
  FolderLock(FolderLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  FolderLock& operator=(FolderLock&&) = delete;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace octamp::experiments
