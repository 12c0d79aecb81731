// One writer per folder: an advisory lock (flock(2)) on FOLDER/.lock, held
// while the object lives. A second sweep or `--resume` on a folder a running
// sweep writes would interleave its records with the first one's (57
// records for 38 points, and a folder no later --resume accepts); with the
// lock it is refused at once, naming the holder. The kernel drops the lock
// when its holder dies, so a killed sweep never leaves a stale one.
#pragma once

#include <string>

namespace clusterlab {

inline constexpr const char* kLockFileName = ".lock";

class FolderLock
{
public:
  FolderLock() = default;
  // Takes the lock of `folder` (which must exist) or throws
  // std::runtime_error "FOLDER is being written by another clusterlab
  // (PID N): ...".
  explicit FolderLock(const std::string& folder);
  ~FolderLock();
  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&)            = delete;
  FolderLock& operator=(const FolderLock&) = delete;

private:
  int m_fd = -1;
};

}  // namespace clusterlab
