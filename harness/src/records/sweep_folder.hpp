// A sweep's folder. Unlike a run's, it is written in place, not renamed
// into place at the end: points.jsonl must survive an interrupted or killed
// sweep so that --resume can continue it. sweep.json says which grid and
// shard the folder holds from the start ("status": "running") and is
// rewritten whole (temporary file, then rename) at the end ("complete").
//
// The folder may be absent or empty; a folder holding a sweep is taken only
// with --resume and only for the same grid and shard; anything else is
// refused before any work.
#pragma once

#include "base/folder_lock.hpp"
#include "records/sweep_points.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace clusterlab {

// Checks and creates `folder` for a sweep whose sweep.json will carry
// `grid` and `shard`, and takes its lock into `lock` (one writer per
// folder); returns the records already there (resume), with a truncated
// last line of points.jsonl dropped (and a line saying so added to
// `warnings`). Throws std::runtime_error with a one-line reason, at once
// when another process holds the folder.
PointLines openSweepFolder(const std::string& folder, const nlohmann::json& grid, const nlohmann::json& shard,
                           bool resume, FolderLock& lock, std::vector<std::string>& warnings);

// sweep.json of `folder`; throws std::runtime_error naming the file when it
// is missing or not a sweep's.
nlohmann::json readSweepJson(const std::string& folder);

// Writes `sweep` as FOLDER/sweep.json through a temporary file and a rename.
void writeSweepJson(const std::string& folder, const nlohmann::json& sweep);

}  // namespace clusterlab
