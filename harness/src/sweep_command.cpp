#include "sweep_command.hpp"

#include "interrupt.hpp"
#include "merge.hpp"
#include "run_command.hpp"
#include "sweep.hpp"
#include "sweep_summary.hpp"

#include <cstdio>

namespace clusterlab {
namespace {

std::string commandLine(int argc, char** argv)
{
  std::string line;
  for(int i = 0; i < argc; ++i)
    line += (i ? " " : "") + std::string(argv[i]);
  return line;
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
};

SweepCommand::SweepCommand(CLI::App& app)
    : m_command(app.add_subcommand("sweep", "Measure the cross product of comma-separated knob lists: points.jsonl, "
                                            "points.csv, sweep.json, comparison sheets, plots")),
      m_text(std::make_shared<Text>())
{
  Text& t = *m_text;
  addRunOptions(*m_command, t.sweep.base, t.run, KnobArity::list);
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
  m_command->footer("\nKnobs a method ignores do not multiply its points: the baselines run once per size.");
}

int SweepCommand::runIfChosen(int argc, char** argv) const
{
  if(!m_command->parsed())
    return -1;
  SweepOptions options = m_text->sweep;
  try
  {
    finishRunOptions(*m_command, options.base, m_text->run, argc, argv);
    options.lists            = m_text->run.lists;
    options.lists.methods    = options.base.methods;
    options.shard            = parseShard(m_text->shard);
    const std::string folder = runSweep(options);
    std::printf("results: %s\n", folder.c_str());
    return 0;
  }
  catch(const Interrupted& e)
  {
    return 128 + e.signal();  // runSweep said how many points it kept
  }
  catch(const std::exception& e)
  {
    std::fprintf(stderr, "clusterlab: %s\n", e.what());
    return 1;
  }
}

MergeCommand::MergeCommand(CLI::App& app)
    : m_command(app.add_subcommand("merge", "Join the shard folders of one sweep (--shard I/N) into one sweep folder")),
      m_text(std::make_shared<Text>())
{
  m_command->add_option("SHARD", m_text->folders, "Every shard folder of the sweep, once each")->required();
  m_command->add_option("--out", m_text->out, "The merged folder (absent or empty)")->required();
}

int MergeCommand::runIfChosen(int argc, char** argv) const
{
  if(!m_command->parsed())
    return -1;
  try
  {
    const std::string folder = mergeSweeps(m_text->folders, m_text->out, commandLine(argc, argv));
    std::printf("results: %s\n", folder.c_str());
    return 0;
  }
  catch(const std::exception& e)
  {
    std::fprintf(stderr, "clusterlab: %s\n", e.what());
    return 1;
  }
}

}  // namespace clusterlab
