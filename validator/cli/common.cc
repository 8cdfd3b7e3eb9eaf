#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <system_error>

#include "cli/internal/commands.h"
#include "common/embedded.h"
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
  cmd.add_option("-D,--define", opts.defines,
                 "NAME=VALUE (or NAME): a macro the host defines before compiling, as "
                 "glslangValidator -D; overrides the spec's \"defines\"")
      ->allow_extra_args(false);
  cmd.add_option("--extract", opts.extract,
                 "js: the shaders are template literals in the JavaScript or TypeScript file "
                 "given; html: <script type=\"x-shader/x-vertex\"> and x-fragment elements of "
                 "the page given")
      ->check(CLI::IsMember({"js", "html"}));
}

namespace {

// The spec's defines, then each --define over them (a name given again takes the new value).
Expected<std::vector<Define>> merged_defines(const spec::Spec& spec,
                                             const std::vector<std::string>& given) {
  std::vector<Define> out = spec.defines;
  for (const auto& g : given) {
    const size_t eq = g.find('=');
    Define d{g.substr(0, eq), eq == std::string::npos ? "1" : g.substr(eq + 1)};
    const bool name_ok = !d.name.empty() && !std::isdigit(static_cast<unsigned char>(d.name[0])) &&
                         std::all_of(d.name.begin(), d.name.end(), [](char c) {
                           return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
                         });
    if (!name_ok || d.value.find('\n') != std::string::npos) {
      return make_error(ErrorKind::Usage, "--define " + g + ": not NAME=VALUE", {},
                        "write --define NUM_POINT_LIGHTS=4 (a macro name, then its value)");
    }
    auto same =
        std::find_if(out.begin(), out.end(), [&](const Define& o) { return o.name == d.name; });
    if (same != out.end()) *same = d;
    else out.push_back(d);
  }
  return out;
}

}  // namespace

void reclaim_positional(std::vector<std::string>& greedy, PairOptions& pair) {
  if (!pair.fragment.empty() || greedy.empty() || !pair.extract.empty()) return;
  auto one = load_text_file(pair.vertex, "shader file");
  // A combined file, or an error load_pair reports.
  if (!one || has_stage_markers(*one) || stage_macros(*one).found()) return;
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
  auto defines = merged_defines(*spec, opts.defines);
  if (!defines) return defines.error();
  if (!opts.extract.empty() && !opts.fragment.empty()) {
    return make_error(ErrorKind::Usage, "--extract reads both stages from one file", {},
                      "give the one script or page, without a second file");
  }
  LoadedPair out{std::move(*spec), {}, {}};
  if (!opts.extract.empty() || opts.fragment.empty()) {
    // One file holding both stages: a script or page (--extract), marker lines
    // (common/stages.h), or a stage macro tested by #ifdef (common/embedded.h).
    auto both = load_text_file(opts.vertex, opts.extract.empty() ? "shader file" : "source file");
    if (!both) return both.error();
    auto stages = stages_of_file(*both, opts.extract);
    if (!stages) return stages.error();
    out.vertex = std::move(stages->vertex);
    out.fragment = std::move(stages->fragment);
  } else {
    auto vs = load_text_file(opts.vertex, "vertex shader");
    if (!vs) return vs.error();
    auto fs = load_text_file(opts.fragment, "fragment shader");
    if (!fs) return fs.error();
    out.vertex = std::move(*vs);
    out.fragment = std::move(*fs);
  }
  for (auto* stage : {&out.vertex, &out.fragment})
    stage->defines.insert(stage->defines.end(), defines->begin(), defines->end());
  return out;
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
