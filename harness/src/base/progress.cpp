#include "base/progress.hpp"

#include <utility>

namespace clusterlab {
namespace {

// Progress is reported from the thread that runs the stages, never from
// inside a parallel loop, so these need no lock.
ProgressSink& sink()
{
  static ProgressSink installed;
  return installed;
}
std::string& prefix()
{
  static std::string text;
  return text;
}

}  // namespace

ProgressSink setProgressSink(ProgressSink next)
{
  return std::exchange(sink(), std::move(next));
}

void progress(const std::string& message)
{
  if(sink())
    sink()(prefix() + message);
}

void progressDone()
{
  if(sink())
    sink()("");
}

void setProgressPrefix(const std::string& text)
{
  prefix() = text;
}

}  // namespace clusterlab
