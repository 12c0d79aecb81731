// The run's report: run.json and summary.txt. run_report.cpp is the only code
// that knows run.json's schema; it formats a RunRecord and never reads
// JSON back.
#pragma once

#include "measure/run_record.hpp"

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace clusterlab {

// run.json's text (schema_version 1).
std::string runJson(const RunRecord& record);

// The run.json `methods` entry of `result` against the flat figures `flat`.
nlohmann::json methodRecordJson(const MethodResult& result, const FlatFigures& flat);

// One line of a sweep's points.jsonl (no newline): the run.json `methods`
// entry of `result` plus "scene" and "schema_version", which is what
// `clusterlab compare` reads. A sweep and a tune write their points with it;
// pointRecord is the same record as a JSON object (run.csv's rows).
nlohmann::json pointRecord(const std::string& sceneName, const MethodResult& result, const FlatFigures& flat);
std::string    pointJson(const std::string& sceneName, const MethodResult& result, const FlatFigures& flat);

// A timed figure's spread over the repeats, as run.json gives it next to the
// figure (its median): n, median, min, max, q1, q3, iqr and the samples.
nlohmann::json spreadJson(const std::vector<double>& samples);
// A MachineLoad, null where the system does not say.
nlohmann::json loadJson(const MachineLoad& load);

// A method's `config` object, as run.json and points.jsonl give it.
nlohmann::json configJson(const std::vector<ConfigValue>& config);
// run.json's `environment` object; sweep.json has the same.
nlohmann::json environmentJson(const Environment& environment, int threads);

// The table of methods, as the terminal and summary.txt show it.
std::string summaryTable(const RunRecord& record);

// Writes run.json and summary.txt into `folder`; returns the summary table
// for the caller to show. Throws std::runtime_error when run.json cannot be
// written.
std::string writeReport(const std::string& folder, const RunRecord& record);

}  // namespace clusterlab
