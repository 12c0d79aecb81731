// The `tune` subcommand's command line (CLI11), kept out of main.cpp.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>

namespace clusterlab {

// Adds `tune` to `app`; `runIfChosen` then runs it when it was chosen.
class TuneCommand
{
public:
  explicit TuneCommand(CLI::App& app);
  // The exit code when `tune` was the subcommand, otherwise -1.
  int runIfChosen(int argc, char** argv) const;

private:
  struct Text;
  CLI::App*             m_command;
  std::shared_ptr<Text> m_text;
};

}  // namespace clusterlab
