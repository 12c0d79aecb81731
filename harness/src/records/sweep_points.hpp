// A sweep's points.jsonl, one record (pointJson) per line: written a whole
// line at a time and flushed to disk as each point is measured, so that an
// interrupted or killed sweep keeps every completed point; read back by
// --resume (which drops a truncated last line) and by merge (which refuses
// one). Also points.csv, the same records flattened for spreadsheets.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace clusterlab {

enum class LastLine
{
  dropIfTruncated,  // --resume: a kill may have cut the last line short
  mustBeWhole,      // merge: every record must be complete
};

struct PointLines
{
  std::vector<nlohmann::json> records;
  size_t                      wholeBytes  = 0;  // the length of the whole lines kept
  bool                        droppedLast = false;
};

// The records of `path` (none when the file does not exist). Throws
// std::runtime_error "PATH:LINE: a damaged record (...)" for a line that is
// not a record (a JSON object with scene, method, config and
// schema_version), except a truncated last line under dropIfTruncated.
PointLines readPointLines(const std::string& path, LastLine lastLine);

// Appends records to points.jsonl, first cutting the file to `keepBytes`
// (what readPointLines kept). Each append is one write(2) of the whole line
// and its newline, then fdatasync.
class PointWriter
{
public:
  PointWriter(const std::string& path, size_t keepBytes);
  ~PointWriter();
  PointWriter(const PointWriter&)            = delete;
  PointWriter& operator=(const PointWriter&) = delete;
  void         append(const std::string& line);

private:
  std::string m_path;
  int         m_fd = -1;
};

// points.csv: the records as one table (base/json_csv.hpp). Throws
// std::runtime_error when the file cannot be written.
void writePointsCsv(const std::string& path, const std::vector<nlohmann::json>& records);

}  // namespace clusterlab
