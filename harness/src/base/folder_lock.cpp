#include "base/folder_lock.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <sys/file.h>
#include <unistd.h>
#include <utility>

namespace clusterlab {

FolderLock::FolderLock(const std::string& folder)
{
  const std::string path = (std::filesystem::path(folder) / kLockFileName).string();
  // O_NOFOLLOW: a symlink planted as .lock is refused, not followed.
  m_fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK, 0644);
  if(m_fd < 0)
    throw std::runtime_error(path + ": cannot create the folder's lock (" + std::strerror(errno) + ")");
  if(::flock(m_fd, LOCK_EX | LOCK_NB) != 0)
  {
    const int     error = errno;
    char          holder[32]{};
    const ssize_t n = ::pread(m_fd, holder, sizeof(holder) - 1, 0);
    ::close(m_fd);
    m_fd = -1;
    if(error != EWOULDBLOCK)
      throw std::runtime_error(path + ": cannot lock the folder (" + std::strerror(error) + ")");
    std::string pid = n > 0 ? std::string(holder, size_t(n)) : "unknown";
    pid.erase(pid.find_last_not_of(" \n") + 1);
    throw std::runtime_error(folder + " is being written by another clusterlab (PID " + pid +
                             "); one writer per sweep folder: wait for it, or choose another --out");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if(::ftruncate(m_fd, 0) != 0 || ::pwrite(m_fd, pid.data(), pid.size(), 0) != ssize_t(pid.size()))
  {
    const std::string reason = std::strerror(errno);
    ::close(m_fd);
    m_fd = -1;
    throw std::runtime_error(path + ": cannot write the folder's lock (" + reason + ")");
  }
}

FolderLock::~FolderLock()
{
  if(m_fd >= 0)
    ::close(m_fd);  // releases the lock
}

FolderLock::FolderLock(FolderLock&& other) noexcept : m_fd(std::exchange(other.m_fd, -1)) {}

FolderLock& FolderLock::operator=(FolderLock&& other) noexcept
{
  if(this != &other)
  {
    if(m_fd >= 0)
      ::close(m_fd);
    m_fd = std::exchange(other.m_fd, -1);
  }
  return *this;
}

}  // namespace clusterlab
