#include "records/sweep_points.hpp"

#include "base/checked_write.hpp"
#include "base/json_csv.hpp"
#include "base/json_depth.hpp"
#include "base/outside_file.hpp"
#include "records/record_key.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <map>
#include <stdexcept>
#include <unistd.h>

namespace clusterlab {
namespace {

using nlohmann::json;

// Whether `line` is a record; the reason why not otherwise.
std::string damage(const std::string& line, json& record)
{
  if(jsonNestedDeeperThan(line, kMaxJsonDepth))
    return "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels";
  record = json::parse(line, nullptr, false);
  if(record.is_discarded())
    return "not JSON";
  try
  {
    recordKey(record);
  }
  catch(const std::runtime_error& e)
  {
    return e.what();
  }
  if(!record.contains("schema_version") || !record["schema_version"].is_number_integer())
    return "no schema_version";
  return "";
}

}  // namespace

PointLines readPointLines(const std::string& path, LastLine lastLine)
{
  PointLines                       result;
  const std::optional<std::string> read = readOutsideFileIfPresent(path, kMaxPointsFileBytes);
  if(!read)
    return result;
  const std::string& text  = *read;
  size_t             start = 0, number = 0;
  while(start < text.size())
  {
    const size_t      end   = text.find('\n', start);
    const bool        whole = end != std::string::npos;
    const std::string line  = text.substr(start, whole ? end - start : std::string::npos);
    ++number;
    json              record;
    const std::string reason = whole ? damage(line, record) : "no newline at its end";
    const bool        last   = !whole || end + 1 == text.size();
    if(!reason.empty() && last && lastLine == LastLine::dropIfTruncated)
    {
      result.droppedLast = true;
      break;
    }
    if(!reason.empty())
      throw std::runtime_error(path + ":" + std::to_string(number) + ": a damaged record (" + reason + ")");
    result.records.push_back(std::move(record));
    start             = end + 1;
    result.wholeBytes = start;
  }
  return result;
}

PointWriter::PointWriter(const std::string& path, size_t keepBytes) : m_path(path)
{
  m_fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if(m_fd < 0 || ::ftruncate(m_fd, off_t(keepBytes)) != 0)
    throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
}

PointWriter::~PointWriter()
{
  if(m_fd >= 0)
    ::close(m_fd);
}

void PointWriter::append(const std::string& line)
{
  const std::string whole = line + "\n";
  size_t            done  = 0;
  while(done < whole.size())
  {
    const ssize_t n = ::write(m_fd, whole.data() + done, whole.size() - done);
    if(n < 0 && errno == EINTR)
      continue;
    if(n <= 0)
      throw std::runtime_error(m_path + ": cannot write: " + std::strerror(errno));
    done += size_t(n);
  }
  if(::fdatasync(m_fd) != 0)
    throw std::runtime_error(m_path + ": cannot flush: " + std::strerror(errno));
}

void writePointsCsv(const std::string& path, const std::vector<json>& records)
{
  writeFileChecked(path, recordsCsv(records));
}

}  // namespace clusterlab
