#include "run/run.hpp"

#include "base/cpu_pin.hpp"
#include "base/interrupt.hpp"
#include "base/machine_load.hpp"
#include "base/messages.hpp"
#include "base/progress.hpp"
#include "base/results_folder.hpp"
#include "base/thread_limit.hpp"
#include "base/timing.hpp"
#include "measure/options_check.hpp"
#include "measure/stages.hpp"
#include "report/pictures.hpp"
#include "report/run_report.hpp"
#include "scene/scene_lookup.hpp"
#include "trace/embree_device.hpp"

#include <chrono>
#include <filesystem>
#include <stdexcept>

namespace clusterlab {
namespace {

namespace fs = std::filesystem;

// The export folder exists when this returns.
void prepareExportFolder(const RunOptions& options)
{
  if(options.exportClusters.empty())
    return;
  std::error_code ec;
  fs::create_directories(options.exportClusters, ec);
  if(ec)
    throw std::runtime_error(options.exportClusters + ": cannot create the folder: " + ec.message());
}

}  // namespace

std::string runClusterlab(const RunOptions& options, std::ostream& out, std::ostream& err)
{
  const auto           start = std::chrono::steady_clock::now();
  const InterruptGuard interrupts;
  const ProgressLine   progressLine;
  const CheckedOptions checked = validateOptions(options);
  printWarnings(err, checked.warnings);
  ResultsFolder folder(options.out, sceneNameOf(options.scene));
  printWarnings(err, folder.strayTemporaries());
  RunOptions run     = options;
  run.exportClusters = folder.inside(options.exportClusters);
  prepareExportFolder(run);
  const CpuPin      pin(options.pinCpus);
  const ThreadLimit threadLimit(options.trace.threads);
  const MachineLoad loadAtStart = loadBeforeRun();
  if(const auto busy = busyMachineWarning(loadAtStart, usedThreads()))
    printWarnings(err, {*busy});
  const PreparedScene scene = prepareScene(options);
  printWarnings(err, scene.loaded.warnings);

  EmbreeDevice              device(options.trace.threads, options.embreeConfig);
  const FlatReference       flat = measureFlat(device, scene, options.trace, options.images);
  std::vector<MethodResult> results;
  size_t                    nextFile = 0;  // the "file" methods are options.clusterFiles, in order
  for(const ClusteringMethod* method : checked.methods)
  {
    checkInterrupt();
    const NamedClusters* file = method->readsClusters ? &options.clusterFiles.at(nextFile++) : nullptr;
    results.push_back(measureMethod(device, scene, flat, *method, run, file));
  }

  checkInterrupt();
  RunRecord record = assembleRecord(options, scene, flat, std::move(results));
  if(options.images)
  {
    progress("writing images");
    record.images = writePictures(folder.temporary().string(), flat, record.methods, options.trace);
  }
  progressDone();
  record.totalSeconds = secondsSince(start);
  record.loadAtStart  = loadAtStart;
  record.loadAtEnd    = currentLoad();
  out << writeReport(folder.temporary().string(), record);
  checkInterrupt();
  return folder.commit().string();
}

}  // namespace clusterlab
