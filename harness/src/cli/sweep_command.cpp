#include "cli/sweep_command.hpp"

#include "cli/run_command.hpp"
#include "cli/terminal.hpp"
#include "cluster/clu_file.hpp"
#include "sweep/merge.hpp"
#include "sweep/sweep.hpp"
#include "sweep/sweep_summary.hpp"

#include <filesystem>
#include <iostream>

namespace clusterlab {
namespace {

bool isRegularFile(const std::string& path)
{
  std::error_code ec;  // a symlink loop is no regular file, not an exception
  return std::filesystem::is_regular_file(path, ec);
}

}  // namespace

struct SweepCommand::Text
{
  SweepOptions sweep;
  RunText      run;
  std::string  shard = "0/1";
};

struct MergeCommand::Text
{
  std::vector<std::string> folders;
  std::string              out;
  uint64_t                 maxPoints = kDefaultMaxGridPoints;
};

SweepCommand::SweepCommand(CLI::App& app)
    : m_command(app.add_subcommand("sweep", "Measure the cross product of comma-separated knob lists: points.jsonl, "
                                            "points.csv, sweep.json, comparison sheets, plots")),
      m_text(std::make_shared<Text>())
{
  Text& t = *m_text;
  addRunOptions(*m_command, t.sweep.base, t.run, OptionSet::sweep);
  m_command
      ->add_option("--shard", t.shard,
                   "I/N: measure only the points whose grid index mod N is I (the same slice on any machine)")
      ->capture_default_str();
  m_command->add_flag("--resume", t.sweep.resume,
                      "Continue the sweep in --out: skip the points already in points.jsonl (same grid and shard)");
  m_command
      ->add_option("--metric", t.sweep.metric,
                   "The figure that ranks points, lower is better (sheets, sweep.json): " + sweepMetricNames())
      ->capture_default_str();
  m_command
      ->add_option("--max-points", t.sweep.maxPoints,
                   "Refuse a grid of more points than this before any work (raise it for a grid meant to be that "
                   "large, sharded over a cluster)")
      ->check(count64())
      ->capture_default_str();
  m_command->footer("\nKnobs a method ignores do not multiply its points: the baselines run once per size.");
}

int SweepCommand::runIfChosen(int argc, char** argv) const
{
  if(!m_command->parsed())
    return -1;
  return exitCodeOf([&] {
    SweepOptions options = m_text->sweep;
    finishRunOptions(*m_command, options.base, m_text->run, argc, argv);
    options.lists         = m_text->run.lists;
    options.lists.methods = options.base.methods;
    for(const NamedClusters& file : options.base.clusterFiles)
      options.lists.clusters.push_back(  // a missing file is refused by the grid's check, with its name
          {file.name, file.path, isRegularFile(file.path) ? cluFileHash(file.path) : ""});
    options.shard = parseShard(m_text->shard);
    return runSweep(options, std::cout, std::cerr);
  });
}

MergeCommand::MergeCommand(CLI::App& app)
    : m_command(app.add_subcommand("merge", "Join the shard folders of one sweep (--shard I/N) into one sweep folder")),
      m_text(std::make_shared<Text>())
{
  m_command->add_option("SHARD", m_text->folders, "Every shard folder of the sweep, once each")->required();
  m_command->add_option("--out", m_text->out, "The merged folder (absent or empty)")->required();
  m_command
      ->add_option("--max-points", m_text->maxPoints,
                   "Refuse shards whose grid has more points than this (as sweep --max-points)")
      ->check(count64())
      ->capture_default_str();
}

int MergeCommand::runIfChosen(int argc, char** argv) const
{
  if(!m_command->parsed())
    return -1;
  return exitCodeOf([&] {
    return mergeSweeps(m_text->folders, m_text->out, joinedCommandLine(argc, argv), std::cout, m_text->maxPoints);
  });
}

}  // namespace clusterlab
