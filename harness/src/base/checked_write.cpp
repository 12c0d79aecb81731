#include "base/checked_write.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace clusterlab {
namespace {

// Writes all of `text` to `fd` and closes it; the errno of the first
// failure, or 0.
int writeAndClose(int fd, std::string_view text, bool sync)
{
  int error = 0;
  for(size_t done = 0; done < text.size();)
  {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if(n < 0 && errno == EINTR)
      continue;
    if(n <= 0)
    {
      error = n < 0 ? errno : ENOSPC;
      break;
    }
    done += size_t(n);
  }
  if(error == 0 && sync && ::fsync(fd) != 0)
    error = errno;
  if(::close(fd) != 0 && error == 0)
    error = errno;
  return error;
}

[[noreturn]] void cannotWrite(const std::filesystem::path& path, int error)
{
  throw std::runtime_error(path.string() + ": cannot write (" + std::strerror(error) + ")");
}

}  // namespace

void writeFileChecked(const std::filesystem::path& path, std::string_view text)
{
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NONBLOCK, 0666);
  if(fd < 0)
    cannotWrite(path, errno);
  if(const int error = writeAndClose(fd, text, false); error != 0)
  {
    std::remove(path.c_str());
    cannotWrite(path, error);
  }
}

void replaceFileChecked(const std::filesystem::path& path, std::string_view text)
{
  std::string temporary = path.string() + ".tmp-XXXXXX";
  const int   fd        = ::mkstemp(temporary.data());
  if(fd < 0)
    cannotWrite(path, errno);
  // mkstemp makes it private (0600); a result file gets the usual mode.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  int error = ::fchmod(fd, 0666 & ~mask) == 0 ? 0 : errno;
  if(error == 0)
    error = writeAndClose(fd, text, true);
  else
    ::close(fd);
  if(error == 0 && std::rename(temporary.c_str(), path.c_str()) != 0)
    error = errno;
  if(error != 0)
  {
    std::remove(temporary.c_str());
    cannotWrite(path, error);
  }
}

}  // namespace clusterlab
