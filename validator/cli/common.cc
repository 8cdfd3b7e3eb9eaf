#include <CLI/CLI.hpp>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <system_error>

#include "cli/internal/commands.h"
#include "common/stages.h"
#include "gl/environment.h"
#include "spec/scenes.h"

namespace fiatlux::cli {

// The bundled spec: $FIATLUX_SPEC_DIR if set; else the installed copy, found relative to the
// executable (<prefix>/bin/fiatlux -> <prefix>/share/fiatlux/specs), so an installed or unpacked
// tree works wherever it lies; else the source tree's specs/ (a build-tree binary).
std::string default_spec_path() {
  if (const char* env = std::getenv("FIATLUX_SPEC_DIR")) return std::string(env) + "/cse167.json";
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto installed = exe.parent_path() / FIATLUX_INSTALLED_SPEC_DIR / "cse167.json";
    if (std::filesystem::is_regular_file(installed, ec))
      return installed.lexically_normal().string();
  }
  return FIATLUX_DEFAULT_SPEC_DIR "/cse167.json";
}

void add_pair_options(CLI::App& cmd, PairOptions& opts) {
  cmd.add_option("--spec", opts.spec,
                 "The light-model spec (JSON). Default: the bundled cse167.json");
  cmd.add_option("--scene", opts.scene,
                 "A scene of the spec (a stage of the assignment): only its lights and terms");
  cmd.add_option("vertex", opts.vertex,
                 "The vertex shader, or one file holding both stages after `#shader vertex` and "
                 "`#shader fragment` lines")
      ->required();
  cmd.add_option("fragment", opts.fragment,
                 "The fragment shader (left out when the first file holds both stages)");
}

void reclaim_positional(std::vector<std::string>& greedy, PairOptions& pair) {
  if (!pair.fragment.empty() || greedy.empty()) return;
  auto one = load_text_file(pair.vertex, "shader file");
  if (!one || has_stage_markers(*one)) return;  // a combined file, or an error load_pair reports
  pair.fragment = pair.vertex;
  pair.vertex = greedy.back();
  greedy.pop_back();
}

Expected<spec::Spec> load_pair_spec(const PairOptions& opts) {
  auto spec = spec::load_spec(opts.spec.empty() ? default_spec_path() : opts.spec);
  if (!spec || opts.scene.empty()) return spec;
  return spec::select_scene(*spec, opts.scene);
}

Expected<LoadedPair> load_pair(const PairOptions& opts) {
  auto spec = load_pair_spec(opts);
  if (!spec) return spec.error();
  if (opts.fragment.empty()) {
    // One file: both stages in it, split at their marker lines (common/stages.h).
    auto both = load_text_file(opts.vertex, "shader file");
    if (!both) return both.error();
    auto stages = split_stages(*both);
    if (!stages) return stages.error();
    return LoadedPair{std::move(*spec), std::move(stages->vertex), std::move(stages->fragment)};
  }
  auto vs = load_text_file(opts.vertex, "vertex shader");
  if (!vs) return vs.error();
  auto fs = load_text_file(opts.fragment, "fragment shader");
  if (!fs) return fs.error();
  return LoadedPair{std::move(*spec), std::move(*vs), std::move(*fs)};
}

int report_error(const Error& e) {
  std::cerr << "fiatlux: " << e.format() << "\n";
  switch (e.kind) {
    case ErrorKind::Usage:
    case ErrorKind::Input: return kExitUsage;
    case ErrorKind::Unavailable:
    case ErrorKind::Internal: return kExitInternal;
  }
  return kExitInternal;
}

void set_driver_environment(const gl::DriverPolicy& policy) {
  for (const auto& v : gl::driver_environment(policy, std::getenv))
    ::setenv(v.name.c_str(), v.value.c_str(), /*overwrite=*/0);
}

bool stdout_is_terminal() { return ::isatty(STDOUT_FILENO) == 1 && !std::getenv("NO_COLOR"); }

}  // namespace fiatlux::cli
