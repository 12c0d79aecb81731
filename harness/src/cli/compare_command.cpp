#include "cli/compare_command.hpp"

#include "compare/compare.hpp"
#include "compare/compare_metrics.hpp"

#include <cstdio>
#include <iostream>

namespace clusterlab {

struct CompareCommand::Text
{
  CompareOptions options;
};

namespace {

std::string metricTable()
{
  std::string table = "\nMetrics (relative tolerance in the worse direction; reported ones never fail):\n";
  for(const MetricRule& rule : compareMetrics())
  {
    char        line[256];
    const char* worse = rule.worse == Worse::higher ? "higher worse" : rule.worse == Worse::lower ? "lower worse" : "-";
    if(rule.gated)
      std::snprintf(line, sizeof(line), "  %-24s gated    %-13s %-7g %s\n", rule.name, worse, rule.tolerance, rule.why);
    else
      std::snprintf(line, sizeof(line), "  %-24s reported %-13s %-7s %s\n", rule.name, "", "", rule.why);
    table += line;
  }
  return table;
}

}  // namespace

CompareCommand::CompareCommand(CLI::App& app)
    : m_command(app.add_subcommand("compare", "Compare two result sets point by point; exit 1 when a gated metric "
                                              "got worse or a BASE point is missing in NEW, 2 for unusable input")),
      m_text(std::make_shared<Text>())
{
  CompareOptions& o = m_text->options;
  m_command->add_option("BASE", o.base, "A run folder, a points.jsonl sweep, or a folder of them (the reference)")
      ->required();
  m_command->add_option("NEW", o.fresh, "The same kinds of input, the results to judge")->required();
  m_command->add_option("--tolerance", o.tolerances, "METRIC=VALUE: a gated metric's relative tolerance")
      ->expected(1)
      ->take_all();
  m_command->add_option("--markdown", o.markdownFile, "Also write the summary as Markdown to this file");
  m_command->add_option("--json", o.jsonFile, "Also write the comparison as JSON to this file");
  m_command
      ->add_option("--gate", o.gate,
                   "METRIC[,METRIC...]: only these gated metrics decide the verdict, the others are reported (e.g. "
                   "judge a knob change on pierced_per_ao_ray without failing on fill)")
      ->expected(1)
      ->take_all();
  m_command->add_flag("--allow-missing", o.allowMissing,
                      "A BASE point that NEW lacks is listed, not a failure (for a deliberate subset; by default "
                      "it fails with exit 1)");
  m_command->add_flag("--ignore-config", o.ignoreConfig,
                      "Match points by scene and method alone, e.g. to compare two knob settings");
  m_command->footer(metricTable());
}

int CompareCommand::runIfChosen() const
{
  if(!m_command->parsed())
    return -1;
  return runCompare(m_text->options, std::cout, std::cerr);
}

}  // namespace clusterlab
