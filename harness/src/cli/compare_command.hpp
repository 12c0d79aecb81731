// The `compare` subcommand's command line (CLI11), kept out of main.cpp.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>

namespace clusterlab {

// Adds `compare` to `app`; `runIfChosen` then runs it when it was chosen.
class CompareCommand
{
public:
  explicit CompareCommand(CLI::App& app);
  // The exit code when `compare` was the subcommand, otherwise -1.
  int runIfChosen() const;

private:
  struct Text;
  CLI::App*             m_command;
  std::shared_ptr<Text> m_text;
};

}  // namespace clusterlab
