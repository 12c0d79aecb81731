// What the command layer does the same way for every command: the command
// line as results record it, the progress line on a terminal, and the one
// mapping from how a command ended to its exit code.
#pragma once

#include <functional>
#include <string>

namespace clusterlab {

// argv joined by spaces, as run.json, sweep.json and tune.json record it.
std::string joinedCommandLine(int argc, char** argv);

// Shows the stages' progress line (base/progress.hpp) on stderr when it is a
// terminal, and nothing in logs and CI.
void showProgressOnTerminal();

// Runs `command`, which returns the results folder it wrote, prints
// "results: FOLDER" and returns the exit code: 0; 1 with "clusterlab: REASON"
// for an error; 128 + the signal (130 for SIGINT, 143 for SIGTERM, as a shell
// reports them) with "clusterlab: REASON" when interrupted.
int exitCodeOf(const std::function<std::string()>& command);

}  // namespace clusterlab
