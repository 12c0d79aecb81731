// Options printed back as a command line: the `clusterlab run` arguments
// that make a run of these options, for a tune's "reproduce the best point"
// line and anyone who wants the long form of a --replay. The option names
// are the knob table's (cluster/knobs.hpp) and option::'s below, which the
// command line registers too.
#pragma once

#include "measure/run_options.hpp"

#include <string>

namespace clusterlab {

namespace option {
inline constexpr const char* kScene         = "--scene";
inline constexpr const char* kTriangles     = "--triangles";
inline constexpr const char* kMethod        = "--method";
inline constexpr const char* kClusters      = "--clusters";
inline constexpr const char* kWidth         = "--width";
inline constexpr const char* kHeight        = "--height";
inline constexpr const char* kViews         = "--views";
inline constexpr const char* kCamera        = "--camera";
inline constexpr const char* kUp            = "--up";
inline constexpr const char* kAoSamples     = "--ao-samples";
inline constexpr const char* kAoDistance    = "--ao-distance";
inline constexpr const char* kPackets       = "--packets";
inline constexpr const char* kThreads       = "--threads";
inline constexpr const char* kPin           = "--pin";
inline constexpr const char* kRepeat        = "--repeat";
inline constexpr const char* kRepeatUntil   = "--repeat-until";
inline constexpr const char* kMaxRepeats    = "--max-repeats";
inline constexpr const char* kRepeatSeconds = "--repeat-seconds";
inline constexpr const char* kEmbreeConfig  = "--embree-config";
}  // namespace option

// " --scene S --min-size N --max-size N --underfill W --overlap W" always,
// then every other option whose value differs from RunOptions{}'s (--triangles
// and --views when they were given, --camera for each camera); no leading
// "clusterlab run", no --out. Words a shell would split are quoted. Parsed
// by `clusterlab run`, the result has these options' knobs, scene, methods,
// views and rays.
std::string runArguments(const RunOptions& options);

// `word` quoted for a POSIX shell when it needs it.
std::string shellQuote(const std::string& word);

}  // namespace clusterlab
