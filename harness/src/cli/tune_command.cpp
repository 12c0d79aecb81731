#include "cli/tune_command.hpp"

#include "cli/run_command.hpp"
#include "cli/terminal.hpp"
#include "trace/views.hpp"
#include "tune/tune.hpp"

#include <iostream>
#include <optional>
#include <sstream>

namespace clusterlab {

struct TuneCommand::Text
{
  tune::TuneOptions options;
  RunText           run;  // the run options a tune shares with `clusterlab run`
  std::string       out;
};

TuneCommand::TuneCommand(CLI::App& app)
    : m_command(app.add_subcommand(
          "tune", "Find the best costUnderfill and costOverlap (and sizes) for one or several scenes: a coarse grid, "
                  "then refinement around the best point; writes points.jsonl, tune.json, summary.txt, pictures")),
      m_text(std::make_shared<Text>())
{
  tune::TuneOptions& o = m_text->options;
  // Modest images: a tune measures tens of points.
  o.run.trace.width     = 320;
  o.run.trace.height    = 240;
  o.run.trace.aoSamples = 4;
  m_command
      ->add_option("--scene", o.scenes,
                   "Built-in scenes or .gltf/.glb files, comma-separated or repeated; "
                   "several: the geometric mean of each scene's ratio to the default")
      ->delimiter(',')
      ->capture_default_str();
  m_command
      ->add_option("--objective", o.objective,
                   "The deterministic metric to minimise: " + tune::objectiveNames() +
                       ". The default, the modelled AO traversal cost of both levels (exact, the same on every CPU), "
                       "counts bottom-level work, so more and emptier clusters do not win for free; pierced_per_* "
                       "count the top level only; visits_per_* are Embree's visits, which change with its ISA")
      ->capture_default_str();
  m_command
      ->add_option("--budget", o.budget,
                   "Points at most, the default config included" + rangeText(size_t(1), tune::kMaxBudget))
      ->check(notNegative())
      ->capture_default_str();
  m_command
      ->add_option("--max-clusters-ratio", o.maxClustersRatio,
                   "Points with more than R times the default config's clusters on a scene are not eligible "
                   "(0: no bound)")
      ->capture_default_str();
  m_command
      ->add_option("--max-clustering-seconds-ratio", o.maxClusteringSecondsRatio,
                   "Points whose clustering takes more than R times the default config's on a scene are not "
                   "eligible (0: no bound; timing, so keep R well above 1)")
      ->capture_default_str();
  m_command
      ->add_option("--verify-repeats", o.verifyRepeats,
                   "At most N rounds that time the best against the default back to back at the end; they stop "
                   "once a sequential sign test decides on every scene (faster, slower, no difference), and the "
                   "tune ends in one line: take the best, keep the default or cannot tell (0: no verification)" +
                       rangeText(0u, tune::kMaxVerifyRepeats))
      ->capture_default_str();
  m_command
      ->add_option("--verify-seconds", o.verifySeconds,
                   "At most S seconds of verification rounds (checked after each round)")
      ->capture_default_str();
  m_command->add_flag(
      "--tune-sizes", o.tuneSizes,
      "Also tune max_size (coarse: half, given, twice; min_size keeps its ratio to it). The pierced and "
      "visit objectives count cluster boxes only, so smaller clusters look better with them: bound "
      "with --max-clusters-ratio");
  addRunOptions(*m_command, o.run, m_text->run, OptionSet::tune);
  m_command->add_option("--out", m_text->out,
                        "Results folder (default: results/runs/tune-SCENE-TIME); if it exists, empty or a previous "
                        "results folder, which is replaced");
  m_command->add_flag("!--no-images", o.pictures, "Skip the pictures (plot_sweep.py)");
}

int TuneCommand::runIfChosen(int argc, char** argv) const
{
  if(!m_command->parsed())
    return -1;
  return exitCodeOf([&] {
    tune::TuneOptions options = m_text->options;
    finishRunOptions(*m_command, options.run, m_text->run, argc, argv);
    return tune::runTune(options, m_text->out, std::cout, std::cerr);
  });
}

}  // namespace clusterlab
