#include <CLI/CLI.hpp>

#include <iostream>
#include <optional>
#include <set>

#include "cli/internal/commands.h"
#include "common/source.h"
#include "gl/backend.h"
#include "hostlint/hostlint.h"
#include "lint/lint.h"
#include "report/lint_report.h"
#include "report/sarif.h"
#include "spec/spec.h"

namespace fiatlux::cli {

void add_lint_command(CLI::App& app, LintOptions& opts) {
  auto* cmd = app.add_subcommand(
      "lint",
      "Check a shader pair against the spec without rendering: compile errors, uniform names and "
      "types, the stage interface. Needs no GL.");
  add_pair_options(*cmd, opts.pair);
  cmd->add_option("--format", opts.format,
                  "Output format: text (default), json, sarif (SARIF 2.1.0, for code scanning) or "
                  "github (GitHub Actions annotations)")
      ->check(CLI::IsMember({"text", "json", "sarif", "github"}));
  cmd->add_option("--host", opts.host,
                  "Host sources (files, or folders walked for C++ .cpp .cc .cxx .h .hpp, Rust .rs, "
                  "JavaScript/TypeScript .js .mjs .ts .tsx .jsx, Python .py) whose uniform and "
                  "attribute lookups are checked against the shaders and the spec");
  cmd->add_option("--host-pair", opts.host_pairs,
                  "VERT,FRAG: another shader program of the project (repeatable). With --host, a "
                  "lookup of that program is not judged against this pair, and a name it declares "
                  "is never an error here");
  cmd->footer(
      "Exit status: 0 no errors (warnings allowed), 1 errors in the shaders (or, with --host, in "
      "the host code's lookups), 2 bad usage or unreadable input.");
}

namespace {

// The --host-pair pairs, compiled (their own diagnostics are not this pair's: dropped).
Expected<std::vector<hostlint::OtherPair>> load_host_pairs(const std::vector<std::string>& pairs) {
  std::vector<hostlint::OtherPair> out;
  for (const auto& p : pairs) {
    const size_t comma = p.find(',');
    if (comma == std::string::npos || comma == 0 || comma + 1 == p.size() ||
        p.find(',', comma + 1) != std::string::npos) {
      return make_error(ErrorKind::Usage, "--host-pair '" + p + "' is not VERT,FRAG", {},
                        "name the vertex and the fragment shader, separated by a comma");
    }
    auto vs = load_text_file(p.substr(0, comma), "vertex shader (--host-pair)");
    if (!vs) return vs.error();
    auto fs = load_text_file(p.substr(comma + 1), "fragment shader (--host-pair)");
    if (!fs) return fs.error();
    DiagnosticSink ignored;
    out.push_back({vs->path, fs->path, frontend::compile(*vs, *fs, ignored)});
  }
  return out;
}

// The uniforms the GL driver keeps in the linked pair, when a driver is present (headless EGL or
// OSMesa); nothing when none is, or the driver does not link the pair.
std::optional<std::set<std::string>> driver_active(const SourceFile& vs, const SourceFile& fs) {
  set_driver_environment(gl::DriverPolicy{});  // the shader cache's policy alone
  auto backend = gl::RenderBackend::create(gl::BackendKind::Auto);
  if (!backend) return std::nullopt;
  const auto build = (*backend)->build_program({vs.path, vs.text, fs.path, fs.text, {}});
  if (!build.ok) return std::nullopt;
  std::set<std::string> names;
  for (const auto& u : build.uniforms) names.insert(u.name);
  return names;
}

}  // namespace

int run_lint_command(const LintOptions& given) {
  LintOptions opts = given;
  reclaim_positional(opts.host, opts.pair);
  reclaim_positional(opts.host_pairs, opts.pair);
  auto pair = load_pair(opts.pair);
  if (!pair) return report_error(pair.error());
  const auto* spec = &pair->spec;
  const auto* vs = &pair->vertex;
  const auto* fs = &pair->fragment;

  std::vector<SourceFile> host;
  hostlint::HostLintOptions host_options{vs->path, fs->path, {}, vs->text, fs->text, std::nullopt};
  if (!opts.host.empty()) {
    auto loaded = hostlint::load_host_sources(opts.host);
    if (!loaded) return report_error(loaded.error());
    host = std::move(*loaded);
    auto others = load_host_pairs(opts.host_pairs);
    if (!others) return report_error(others.error());
    host_options.others = std::move(*others);
  }

  auto result = lint::run_lint(*spec, *vs, *fs);
  if (!opts.host.empty() && result.compiled.ok())
    host_options.driver_active = driver_active(*vs, *fs);
  if (!opts.host.empty()) {
    hostlint::run_host_lint(*spec, result.compiled, host, result.diagnostics, host_options);
    result.diagnostics.sort();
  }
  if (opts.format == "json") {
    std::cout << report::lint_json(result.diagnostics).dump(2) << "\n";
  } else if (opts.format == "sarif") {
    report::SarifOptions so{FIATLUX_VERSION, lint::rule_catalog(), fs->path};
    if (!opts.host.empty())
      so.rules.insert(so.rules.end(), hostlint::rule_catalog().begin(),
                      hostlint::rule_catalog().end());
    std::cout << report::sarif_json(result.diagnostics, so).dump(2) << "\n";
  } else if (opts.format == "github") {
    std::cout << report::github_annotations(result.diagnostics);
  } else {
    std::cout << report::lint_text(result.diagnostics, {stdout_is_terminal()});
  }
  return result.errors() > 0 ? kExitFail : kExitOk;
}

}  // namespace fiatlux::cli
