// A one-line status of long work ("clusterlib: tracing view 2/3"), reported
// by the stages and shown by whoever runs them. The library never writes to
// the terminal itself: the command layer installs the sink that does
// (cli/terminal.cpp), so tests, benchmarks and logs stay quiet.
#pragma once

#include <functional>
#include <string>

namespace clusterlab {

// Receives the whole line to show (prefix and message), or "" to clear it.
using ProgressSink = std::function<void(const std::string& line)>;

// Installs `sink` (empty: quiet, the default) and returns the previous one.
ProgressSink setProgressSink(ProgressSink sink);

// Shows `message` after the prefix.
void progress(const std::string& message);
// Clears the line.
void progressDone();
// Text shown before every message (a sweep's points done and time left);
// empty: none.
void setProgressPrefix(const std::string& prefix);

// Clears the line however a scope ends.
struct ProgressLine
{
  ProgressLine()                               = default;
  ProgressLine(const ProgressLine&)            = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  ~ProgressLine() { progressDone(); }
};

}  // namespace clusterlab
