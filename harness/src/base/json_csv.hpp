// JSON records as one CSV table for spreadsheets and pandas: a sweep's
// points.csv and a run's run.csv, the same columns for the same fields.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace clusterlab {

// A header row, then one row per record; columns are scene, method, then
// every other field in the first record's order (nested keys joined with
// '.', arrays joined with ';'), then fields only later records have. Cells
// holding a comma, a quote or a newline are quoted.
std::string recordsCsv(const std::vector<nlohmann::json>& records);

}  // namespace clusterlab
