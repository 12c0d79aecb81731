// The points `clusterlab compare` compares, read from result folders: a run
// folder (run.json), a sweep (points.jsonl: one JSON object per line with a
// run.json `methods` entry's fields plus `scene` and `schema_version`), or a
// folder whose subfolders are any of these (a reference set). Knows nothing
// of metrics or tolerances.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace clusterlab {

// The schema version of the results this build writes (run.json,
// points.jsonl, tune.json, compare.json) and the only one compare reads.
inline constexpr int kResultsSchemaVersion = 1;

// One measured point: a method with its config on a scene.
struct ComparePoint
{
  std::string    scene;       // the scene's name
  std::string    method;      // e.g. clusterlib
  nlohmann::json config;      // the method's config object
  nlohmann::json fields;      // the point's figures (a `methods` entry)
  nlohmann::json conditions;  // what was measured: triangles and trace settings (null when not given)
  std::string    origin;      // the file it came from, for messages

  // scene, method and (unless left out) config in one string: points with
  // equal keys match.
  std::string key(bool withConfig = true) const;
};

struct PointSet
{
  std::vector<ComparePoint> points;
  std::vector<int>          schemaVersions;  // distinct, in the order met
};

// All points under `path`. Throws std::runtime_error naming the file for an
// unreadable path, malformed JSON, or a point without scene, method, config
// or schema_version.
PointSet loadPoints(const std::string& path);

}  // namespace clusterlab
