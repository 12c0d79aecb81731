// The sweep's comparison sheet, one per scene and method with more than one
// point: the cluster-visit heatmaps (view 0) of the points at the grid's
// corners (every knob that varies at its lowest or highest value) and of the
// best point by the metric, all on one scale.
#pragma once

#include "measure/run_record.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace clusterlab {

// Which of one scene and method's records (grid order) the sheet shows:
// the corners in grid order, then the best point when it is not a corner.
// best: the record with the lowest value of `metric` (the first of equals);
// records.size() when none has a value.
struct SheetSelection
{
  std::vector<size_t> rows;
  size_t              best    = 0;
  size_t              corners = 0;  // rows[0 .. corners) are corners
};
SheetSelection selectSheetRows(const std::vector<nlohmann::json>& records, const std::string& metric);

// The config keys whose values differ between the records, sorted.
std::vector<std::string> varyingKnobs(const std::vector<nlohmann::json>& records);

// One row of the sheet: a point's record and its pictures.
struct SheetPoint
{
  nlohmann::json record;
  ViewPictures   pictures;  // of view 1
  bool           best = false, corner = false;
};
// Writes sheet_SCENE_METHOD.png into `folder` and returns its name.
// `knobs` label each row. Throws std::runtime_error when it cannot be
// written.
std::string writeSweepSheet(const std::string& folder, const std::vector<SheetPoint>& points,
                            const std::vector<std::string>& knobs, const std::string& metric,
                            const TraceSettings& trace);

}  // namespace clusterlab
