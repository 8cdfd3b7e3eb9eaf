// `fiatlux explain OUT/NAME/report.json [TERM]`: a regrade request answered from the record.
#include <CLI/CLI.hpp>

#include <iostream>

#include "cli/internal/commands.h"
#include "common/source.h"
#include "grade/explain.h"

namespace fiatlux::cli {

void add_explain_command(CLI::App& app, ExplainCommandOptions& opts) {
  auto* cmd = app.add_subcommand(
      "explain", "How each point of one graded submission was decided, from its report.json");
  cmd->add_option("report", opts.report, "OUT/NAME/report.json, as fiatlux grade wrote it")
      ->required();
  cmd->add_option("term", opts.term, "One term id (diffuse, attenuation, ...); all when left out");
}

int run_explain_command(const ExplainCommandOptions& opts) {
  SourceLimits limits;
  limits.max_bytes = 64u << 20;  // a record is not a shader
  auto file = load_text_file(opts.report, "grade record", limits);
  if (!file) return report_error(file.error());
  auto report = nlohmann::json::parse(file->text, nullptr, false);
  if (report.is_discarded())
    return report_error(make_error(ErrorKind::Input, "'" + opts.report + "' is not JSON", {},
                                   "give the report.json that fiatlux grade wrote"));
  auto text = grade::explain_text(report, opts.term);
  if (!text) return report_error(text.error());
  std::cout << *text;
  return kExitOk;
}

}  // namespace fiatlux::cli
