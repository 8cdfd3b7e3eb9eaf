// `fiatlux spec init --from VERT FRAG`: drafts a spec from a reference solution (draft/draft.h),
// writes it, says what it guessed and what it could not map, then checks the same solution under
// the draft.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <optional>
#include <regex>
#include <iostream>

#include "check/check.h"
#include "cli/internal/commands.h"
#include "cli/internal/spec_settle.h"
#include "draft/draft.h"
#include "frontend/frontend.h"
#include "report/atomic_write.h"
#include "report/lint_report.h"
#include "spec/spec.h"

namespace fiatlux::cli {

void add_spec_command(CLI::App& app, SpecCommandOptions& opts) {
  auto* spec = app.add_subcommand(
      "spec", "Work with specs: 'spec init' drafts one from a reference solution");
  spec->require_subcommand(1);
  auto* init = spec->add_subcommand(
      "init",
      "Draft a spec from an instructor's reference solution: its uniforms and vertex inputs mapped "
      "onto the model by name and type, every guess said; then check the solution under it.");
  init->add_option("--from", opts.from, "The reference solution: VERT FRAG")
      ->expected(2)
      ->required();
  init->add_option(
          "--like", opts.like,
          "Take the conventions of a bundled spec (cse167: the slides'; learnopengl); "
          "without it they are read from the members and the fragment shader's text, as guesses")
      ->check(CLI::IsMember({"cse167", "learnopengl"}));
  init->add_option("--out", opts.out, "Write the spec to FILE (default: stdout)");
  init->add_option("--name", opts.name, "The spec's name (default: the solution's folder name)");
  init->add_flag("--no-check", opts.no_check, "Do not check the solution under the draft");
  init->add_option("--backend", opts.backend,
                   "GL backend for the check: auto (EGL, then OSMesa), egl, egl-device, osmesa")
      ->check(CLI::IsMember({"auto", "egl", "egl-device", "osmesa"}));
  init->add_option("--quality", opts.quality,
                   "The check's quality: quick, standard (default), thorough")
      ->check(CLI::IsMember({"quick", "standard", "thorough"}));
  init->footer(
      "Prints one line per guess ('guess: ...'), per uniform left out ('not mapped: ...') and per "
      "thing a spec needs that the solution lacks ('missing: ...') to stderr.\n"
      "Exit status: 0 the draft is complete and the solution passes under it (or --no-check, or no "
      "GL driver), 1 something required could not be mapped or the check fails, 2 bad usage or "
      "input (an unreadable file, shaders that do not compile).");
}

namespace {

void print_notes(const char* what, const std::vector<draft::Note>& notes) {
  for (const auto& n : notes) {
    std::cerr << what << ": " << n.message;
    if (n.where.known()) std::cerr << " (" << n.where.str() << ")";
    if (std::string(what) == "guess") std::cerr << " [" << draft::guess_confidence(n) << "]";
    std::cerr << "\n";
  }
}

}  // namespace

namespace {

// The draft's options: --like, the solution's file names and text, the name (its folder's).
draft::DraftOptions draft_options(const SpecCommandOptions& opts, const SourceFile& vs,
                                  const SourceFile& fs) {
  namespace fsys = std::filesystem;
  draft::DraftOptions dopt;
  dopt.like = opts.like;
  dopt.vertex_file = fsys::path(opts.from[0]).filename().string();
  dopt.fragment_file = fsys::path(opts.from[1]).filename().string();
  dopt.fragment_source = fs.text;
  dopt.vertex_source = vs.text;
  dopt.name = opts.name;
  if (dopt.name.empty()) {
    dopt.name = fsys::absolute(fsys::path(opts.from[0]))
                    .lexically_normal()
                    .parent_path()
                    .filename()
                    .string();
    if (dopt.name.empty()) dopt.name = "draft";
  }
  return dopt;
}

bool to_stdout(const SpecCommandOptions& opts) { return opts.out.empty() || opts.out == "-"; }

// The solution checked under the loaded draft, its verdict said on stderr: the exit code.
int check_under_draft(const SpecCommandOptions& opts, const spec::Spec& loaded,
                      const SourceFile& vs, const SourceFile& fs) {
  auto kind = gl::parse_backend_kind(opts.backend);
  if (!kind) return report_error(kind.error());
  check::CheckOptions copt;
  copt.backend = *kind;
  copt.quality = *check::parse_quality(opts.quality);
  copt.cost = false;
  const auto checked = check::run_check(loaded, vs, fs, copt);
  if (checked.verdict == check::Verdict::Error) {
    std::cerr << "check: skipped: no GL driver (" << checked.error
              << "); run 'fiatlux check --spec DRAFT' where one is\n";
    return kExitOk;
  }
  if (checked.verdict == check::Verdict::Pass) {
    int passed = 0;
    for (const auto& t : checked.terms) passed += t.status == check::TermStatus::Pass;
    std::cerr << "check: pass: the solution passes under the draft (" << passed << " terms)\n";
    return kExitOk;
  }
  if (checked.lint.stopping() > 0) {
    std::cerr << report::lint_text(checked.lint.diagnostics, {false});
    std::cerr << "check: FAIL: the solution does not lint under the draft\n";
    return kExitFail;
  }
  std::cerr << "check: FAIL: under the draft the solution fails";
  const char* sep = " ";
  for (const auto& t : checked.terms) {
    if (t.status != check::TermStatus::Fail) continue;
    std::cerr << sep << t.id;
    sep = ", ";
    if (t.diagnosis && t.diagnosis->explained()) {
      std::cerr << " (mistake";
      for (const auto& m : t.diagnosis->mistakes) std::cerr << " " << m;
      std::cerr << ")";
    }
  }
  std::cerr << "\n  hint: a failing term usually means a wrong guess among the conventions above; "
               "fix it in the draft, or give --like\n";
  return kExitFail;
}

}  // namespace

int run_spec_command(const SpecCommandOptions& opts) {
  if (opts.from.size() != 2)
    return report_error(make_error(ErrorKind::Usage, "--from takes two files: VERT FRAG"));
  auto vs = load_text_file(opts.from[0], "vertex shader");
  if (!vs) return report_error(vs.error());
  auto fs = load_text_file(opts.from[1], "fragment shader");
  if (!fs) return report_error(fs.error());

  DiagnosticSink sink;
  auto compiled = frontend::compile(*vs, *fs, sink);
  if (!compiled.ok()) {
    sink.sort();
    std::cerr << report::lint_text(sink, {false});
    std::cerr << "fiatlux: the reference solution does not compile: no spec drafted\n";
    return kExitUsage;
  }

  auto result = draft::draft_spec(compiled.reflection, draft_options(opts, *vs, *fs));
  if (result.complete() && !opts.no_check) {
    // A draft the solution fails has a convention the text misread: let the check settle it.
    set_driver_environment(check::driver_policy(*check::parse_quality(opts.quality)));
    auto kind = gl::parse_backend_kind(opts.backend);
    if (!kind) return report_error(kind.error());
    settle_draft(*kind, compiled.reflection, *vs, *fs, result);
  }
  draft::mark_guesses(result);
  const std::string text = draft::format_spec(result.spec);

  print_notes("guess", result.guesses);
  print_notes("not mapped", result.unmapped);
  print_notes("missing", result.missing);

  if (to_stdout(opts)) {
    std::cout << text << std::flush;
  } else if (auto written = report::write_file_atomic(opts.out, text); !written) {
    return report_error(written.error());
  }
  const std::string where = to_stdout(opts) ? "the spec on stdout" : opts.out;
  if (!result.complete()) {
    std::cerr << "fiatlux: " << where << " is not a valid spec yet: " << result.missing.size()
              << " required " << (result.missing.size() == 1 ? "entry" : "entries")
              << " could not be mapped (the 'missing:' lines); add them by hand\n";
    return kExitFail;
  }
  auto loaded = spec::parse_spec(to_stdout(opts) ? "<draft>" : opts.out, text);
  if (!loaded) {
    std::cerr << "fiatlux: internal error: the drafted spec does not load: "
              << loaded.error().format() << "\n";
    return kExitInternal;
  }
  std::cerr << "fiatlux: drafted " << where << ": " << result.guesses.size() << " guesses, "
            << result.unmapped.size() << " uniforms not mapped\n";
  if (opts.no_check) return kExitOk;
  return check_under_draft(opts, *loaded, *vs, *fs);
}

}  // namespace fiatlux::cli
