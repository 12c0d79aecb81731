// The `sweep` and `merge` subcommands' command lines (CLI11), kept out of
// main.cpp. sweep registers every option of `run` (run_command.hpp) with
// list-valued knobs.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>

namespace clusterlab {

class SweepCommand
{
public:
  explicit SweepCommand(CLI::App& app);
  // The exit code when `sweep` was the subcommand, otherwise -1.
  int runIfChosen(int argc, char** argv) const;

private:
  struct Text;
  CLI::App*             m_command;
  std::shared_ptr<Text> m_text;
};

class MergeCommand
{
public:
  explicit MergeCommand(CLI::App& app);
  // The exit code when `merge` was the subcommand, otherwise -1.
  int runIfChosen(int argc, char** argv) const;

private:
  struct Text;
  CLI::App*             m_command;
  std::shared_ptr<Text> m_text;
};

}  // namespace clusterlab
